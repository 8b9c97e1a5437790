#!/usr/bin/env python3
"""Generates the vendor-neutral C++ message types and their CDR codec from idl/*.idl.

Why our own generator: the services must not see vendor headers (DESIGN.md section 2), and
fastddsgen's types include Fast DDS headers while idlc's include Cyclone's. So the services
use plain structs generated here; the bus carries their serialized bytes, which both vendors
(and the MCAP recorder) take as they are. The encoding is plain CDR (XCDR1), little endian,
with the 4-byte encapsulation header, which is what fastddsgen's and idlc's code produce for
@final types; tests/bus checks that byte for byte against fastddsgen's serializer.

It reads the subset of IDL that idl/flight.idl uses: modules, @final structs of primitives,
bounded strings, fixed (multi-dimensional) arrays and nested structs, and the comment
"// topic: Name" before a struct that makes it a topic. Anything else is an error.

Usage: generate_messages.py OUTPUT_HEADER IDL_FILE...
"""
import re
import sys

PRIMITIVES = {
    # idl name: (C++ type, CDR size and alignment in bytes)
    "unsigned long long": ("std::uint64_t", 8),
    "long long": ("std::int64_t", 8),
    "unsigned long": ("std::uint32_t", 4),
    "long": ("std::int32_t", 4),
    "unsigned short": ("std::uint16_t", 2),
    "short": ("std::int16_t", 2),
    "double": ("double", 8),
    "float": ("float", 4),
    "boolean": ("bool", 1),
    "octet": ("std::uint8_t", 1),
    "char": ("char", 1),
}


class IdlError(Exception):
    pass


class Field:
    def __init__(self, type_name, name, dims, bound, comment):
        self.type_name = type_name  # primitive name, "string", or a struct name
        self.name = name
        self.dims = dims  # list of ints, outermost first
        self.bound = bound  # string bound, or None
        self.comment = comment


class Struct:
    def __init__(self, module, name, topic, fields, comment):
        self.module = module
        self.name = name
        self.topic = topic
        self.fields = fields
        self.comment = comment

    @property
    def type_name(self):
        return f"{self.module}::{self.name}"


def parse(path, text):
    structs = []
    lines = text.splitlines()
    module = None
    pending_topic = None
    pending_final = False
    i = 0
    current = None
    while i < len(lines):
        raw = lines[i]
        i += 1
        code, _, comment = raw.partition("//")
        code = code.strip()
        comment = comment.strip()
        topic_match = re.match(r"topic:\s*(\w+)", comment)
        if not code:
            if topic_match:
                pending_topic = topic_match.group(1)
            continue
        where = f"{path}:{i}"
        if current is None:
            m = re.fullmatch(r"module\s+(\w+)\s*\{", code)
            if m:
                if module is not None:
                    raise IdlError(f"{where}: nested modules are not supported")
                module = m.group(1)
                continue
            if code == "@final":
                pending_final = True
                continue
            m = re.fullmatch(r"(@final\s+)?struct\s+(\w+)\s*\{", code)
            if m:
                if module is None:
                    raise IdlError(f"{where}: struct outside a module")
                if not (pending_final or m.group(1)):
                    raise IdlError(f"{where}: struct {m.group(2)} must be @final")
                current = Struct(module, m.group(2), pending_topic, [], comment)
                pending_topic = None
                pending_final = False
                continue
            if code == "};":
                module = None
                continue
            raise IdlError(f"{where}: cannot read '{code}'")
        if code == "};":
            structs.append(current)
            current = None
            continue
        m = re.fullmatch(r"(.+?)\s+(\w+)((?:\s*\[\s*\d+\s*\])*)\s*;", code)
        if not m:
            raise IdlError(f"{where}: cannot read member '{code}'")
        type_text = " ".join(m.group(1).split())
        dims = [int(d) for d in re.findall(r"\[\s*(\d+)\s*\]", m.group(3))]
        bound = None
        sm = re.fullmatch(r"string\s*<\s*(\d+)\s*>", type_text)
        if sm:
            type_text, bound = "string", int(sm.group(1))
        elif type_text == "string":
            raise IdlError(f"{where}: strings must be bounded (string<N>) so sizes are known")
        elif type_text not in PRIMITIVES and type_text not in {s.name for s in structs}:
            raise IdlError(f"{where}: unknown type '{type_text}'")
        current.fields.append(Field(type_text, m.group(2), dims, bound, comment))
    if current is not None:
        raise IdlError(f"{path}: struct {current.name} is not closed")
    return structs


def cpp_type(field):
    if field.type_name == "string":
        base = "std::string"
    elif field.type_name in PRIMITIVES:
        base = PRIMITIVES[field.type_name][0]
    else:
        base = field.type_name
    for n in reversed(field.dims):
        base = f"std::array<{base}, {n}>"
    return base


def max_size(structs_by_name, struct, offset):
    """Largest CDR size of struct starting at offset (alignment is relative to the body)."""
    for f in struct.fields:
        count = 1
        for n in f.dims:
            count *= n
        for _ in range(count):
            if f.type_name == "string":
                offset = (offset + 3) // 4 * 4 + 4 + f.bound + 1
            elif f.type_name in PRIMITIVES:
                size = PRIMITIVES[f.type_name][1]
                offset = (offset + size - 1) // size * size + size
            else:
                offset = max_size(structs_by_name, structs_by_name[f.type_name], offset)
    return offset


def element_loops(field, access, body_fn):
    """Nested loops over a field's array dimensions; body_fn gets the element expression."""
    lines = []
    expr = access
    indent = "  "
    for depth, _ in enumerate(field.dims):
        var = "ijk"[depth]
        lines.append(f"{indent}for (auto& {var}_{field.name} : {expr}) {{")
        expr = f"{var}_{field.name}"
        indent += "  "
    lines += [indent + l for l in body_fn(expr)]
    for _ in field.dims:
        indent = indent[:-2]
        lines.append(f"{indent}}}")
    return lines


def prelude(idl_sources):
    return [
        "// Generated by idl/generate_messages.py from " + ", ".join(p for p, _ in idl_sources) + ".",
        "// Do not edit: change the IDL instead.",
        "#pragma once",
        "",
        '#include "flight/cdr.hpp"',
        "",
        "#include <array>",
        "#include <cstdint>",
        "#include <string>",
        "#include <string_view>",
        "",
    ]


def struct_definitions(structs):
    out = []
    for s in structs:
        if s.topic:
            out.append(f"// Topic \"{s.topic}\".")
        out.append(f"struct {s.name} {{")
        for f in s.fields:
            unit = f"  // {f.comment}" if f.comment else ""
            out.append(f"  {cpp_type(f)} {f.name}{{}};{unit}")
        out.append(f"  bool operator==(const {s.name}&) const = default;")
        out += ["};", ""]
    return out


def codec_function(s, signature, call, element_const):
    """cdr_write or cdr_read of struct s: call(kind, expr, field) is one field's statement."""
    out = [signature]
    for f in s.fields:
        def body(expr, f=f):
            kind = "string" if f.type_name == "string" else "primitive" if f.type_name in PRIMITIVES else "struct"
            return [call(kind, expr, f)]
        if f.dims:
            loops = element_loops(f, f"m.{f.name}", body)
            out.extend(l.replace("auto&", "const auto&") if element_const else l for l in loops)
        else:
            out.extend("  " + l for l in body(f"m.{f.name}"))
    out += ["}", ""]
    return out


def codec(structs):
    out = []
    for s in structs:
        def write_call(kind, expr, f, s=s):
            return {"string": f'out.string({expr}, {f.bound}, "{s.name}.{f.name}");',
                    "primitive": f"out.primitive({expr});", "struct": f"cdr_write(out, {expr});"}[kind]

        def read_call(kind, expr, f, s=s):
            return {"string": f'in.string({expr}, {f.bound}, "{s.name}.{f.name}");',
                    "primitive": f"in.primitive({expr});", "struct": f"cdr_read(in, {expr});"}[kind]

        out += codec_function(s, f"inline void cdr_write(cdr::Writer& out, const {s.name}& m) {{", write_call, True)
        out += codec_function(s, f"inline void cdr_read(cdr::Reader& in, {s.name}& m) {{", read_call, False)
    return out


def field_visitors(structs, by_name):
    """visit_fields: v(name, value) for every scalar leaf (for CSV, JSON and reports)."""
    out = []
    w = out.append
    for s in structs:
        w("template <class Visitor>")
        w(f"void visit_fields(const {s.name}& m, Visitor&& v, const std::string& prefix = \"\") {{")
        for f in s.fields:
            if not f.dims:
                if f.type_name in by_name:
                    w(f'  visit_fields(m.{f.name}, v, prefix + "{f.name}.");')
                else:
                    w(f'  v(prefix + "{f.name}", m.{f.name});')
                continue
            # Arrays: name[i][j].
            expr = f"m.{f.name}"
            indent = "  "
            name_expr = f'prefix + "{f.name}"'
            for depth, n in enumerate(f.dims):
                var = "ijk"[depth]
                w(f"{indent}for (std::size_t {var} = 0; {var} < {n}; ++{var}) {{")
                indent += "  "
                expr += f"[{var}]"
                name_expr += f' + "[" + std::to_string({var}) + "]"'
            if f.type_name in by_name:
                w(f"{indent}visit_fields({expr}, v, {name_expr} + \".\");")
            else:
                w(f"{indent}v({name_expr}, {expr});")
            for _ in f.dims:
                indent = indent[:-2]
                w(f"{indent}}}")
        w("}")
        w("")
    return out


def value_visitors(structs, by_name):
    """visit_values: v(value) without names (cheap enough for every message of the lock-step)."""
    out = []
    for s in structs:
        out.append("template <class Visitor>")
        out.append(f"void visit_values(const {s.name}& m, Visitor&& v) {{")
        for f in s.fields:
            leaf = (lambda e, f=f: f"visit_values({e}, v);" if f.type_name in by_name else f"v({e});")
            if not f.dims:
                out.append("  " + leaf(f"m.{f.name}"))
                continue
            for line in element_loops(f, f"m.{f.name}", lambda e, f=f: [leaf(e)]):
                out.append(line.replace("auto&", "const auto&"))
        out += ["}", ""]
    return out


def topic_list(structs, by_name, module, idl_sources):
    """The traits of every topic type, the topic list and the IDL text."""
    out = []
    w = out.append
    w("namespace flight {")
    w("")
    w("template <class T>")
    w("struct TopicTraits;  // defined for every topic type below")
    w("")
    topics = [s for s in structs if s.topic]
    for s in topics:
        size = 4 + max_size(by_name, s, 0)
        w("template <>")
        w(f"struct TopicTraits<{module}::msg::{s.name}> {{")
        w(f'  static constexpr std::string_view topic_name = "{s.topic}";')
        w(f'  static constexpr std::string_view type_name = "{s.type_name}";')
        w(f"  static constexpr std::size_t max_serialized_size = {size};  // [bytes] with the encapsulation header")
        w("};")
        w("")
    w("struct TopicDescription {")
    w("  std::string_view topic_name;")
    w("  std::string_view type_name;")
    w("  std::size_t max_serialized_size;  // [bytes]")
    w("};")
    w("")
    w("// Every topic of the IDL, in the order of the file (the recorder subscribes to all of them).")
    w(f"inline constexpr std::array<TopicDescription, {len(topics)}> all_topics{{{{")
    for s in topics:
        w(f"    {{TopicTraits<{module}::msg::{s.name}>::topic_name, TopicTraits<{module}::msg::{s.name}>::type_name,")
        w(f"     TopicTraits<{module}::msg::{s.name}>::max_serialized_size}},")
    w("}};")
    w("")
    w("// The IDL text itself, for self-describing recordings (MCAP schema encoding omgidl).")
    for path, text in idl_sources:
        stem = re.sub(r"\W", "_", path.rsplit("/", 1)[-1].rsplit(".", 1)[0])
        w(f'inline constexpr std::string_view idl_text_{stem} = R"IDL({text})IDL";')
    w("")
    w("}  // namespace flight")
    return out


def generate(structs, idl_sources):
    by_name = {s.name: s for s in structs}
    modules = sorted({s.module for s in structs})
    if len(modules) != 1:
        raise IdlError("exactly one module is supported")
    module = modules[0]
    out = prelude(idl_sources) + [f"namespace {module}::msg {{", ""]
    out += struct_definitions(structs) + codec(structs) + field_visitors(structs, by_name)
    out += value_visitors(structs, by_name) + ["}  // namespace " + module + "::msg", ""]
    out += topic_list(structs, by_name, module, idl_sources)
    return "\n".join(out) + "\n"


def main(argv):
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    output, paths = argv[1], argv[2:]
    sources = []
    structs = []
    try:
        for p in paths:
            with open(p, encoding="utf-8") as fh:
                text = fh.read()
            sources.append((p, text))
            structs += parse(p, text)
        code = generate(structs, sources)
    except (IdlError, OSError) as error:
        sys.stderr.write(f"generate_messages.py: {error}\n")
        return 1
    with open(output, "w", encoding="utf-8") as fh:
        fh.write(code)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
