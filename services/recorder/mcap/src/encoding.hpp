#pragma once
// Little-endian encoding of MCAP's primitive fields, and a bounds-checked cursor to read
// them back: every read checks the bytes are there, so a damaged file gives a FormatError.
#include "mcap/records.hpp"

#include <cstring>
#include <span>
#include <string>
#include <vector>

namespace flight::mcap::detail {

class Encoder {
 public:
  explicit Encoder(std::vector<std::uint8_t>& out) : out_(out) {}
  template <class T>
  void uint(T value) {
    for (std::size_t i = 0; i < sizeof(T); ++i) out_.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
  }
  void u8(std::uint8_t v) { uint(v); }
  void u16(std::uint16_t v) { uint(v); }
  void u32(std::uint32_t v) { uint(v); }
  void u64(std::uint64_t v) { uint(v); }
  void bytes(std::span<const std::uint8_t> b) { out_.insert(out_.end(), b.begin(), b.end()); }
  void string(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    out_.insert(out_.end(), s.begin(), s.end());
  }
  // A uint32 byte-length prefix written later: returns where it is.
  std::size_t begin_length32() { const std::size_t at = out_.size(); u32(0); return at; }
  void end_length32(std::size_t at) {
    const auto length = static_cast<std::uint32_t>(out_.size() - at - 4);
    for (int i = 0; i < 4; ++i) out_[at + i] = static_cast<std::uint8_t>(length >> (8 * i));
  }

 private:
  std::vector<std::uint8_t>& out_;
};

class Cursor {
 public:
  // what: the record being read, for messages; base: file offset of bytes[0].
  Cursor(std::span<const std::uint8_t> bytes, std::string what, std::uint64_t base)
      : bytes_(bytes), what_(std::move(what)), base_(base) {}
  template <class T>
  T uint() {
    need(sizeof(T), "an integer");
    T value = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) value |= static_cast<T>(static_cast<T>(bytes_[at_ + i]) << (8 * i));
    at_ += sizeof(T);
    return value;
  }
  std::uint8_t u8() { return uint<std::uint8_t>(); }
  std::uint16_t u16() { return uint<std::uint16_t>(); }
  std::uint32_t u32() { return uint<std::uint32_t>(); }
  std::uint64_t u64() { return uint<std::uint64_t>(); }
  std::span<const std::uint8_t> bytes(std::uint64_t n) {
    need(n, "bytes");
    auto out = bytes_.subspan(at_, static_cast<std::size_t>(n));
    at_ += static_cast<std::size_t>(n);
    return out;
  }
  std::string string() {
    const auto b = bytes(u32());
    return std::string(b.begin(), b.end());
  }
  std::span<const std::uint8_t> rest() { return bytes(remaining()); }
  std::size_t remaining() const { return bytes_.size() - at_; }
  std::size_t position() const { return at_; }
  [[noreturn]] void fail(const std::string& why) const {
    throw FormatError(what_ + " at byte " + std::to_string(base_ + at_) + ": " + why);
  }

 private:
  void need(std::uint64_t n, const char* thing) const {
    if (n > remaining())
      fail(std::string("truncated: needs ") + std::to_string(n) + " bytes for " + thing + ", " +
           std::to_string(remaining()) + " left");
  }
  std::span<const std::uint8_t> bytes_;
  std::string what_;
  std::uint64_t base_;
  std::size_t at_ = 0;
};

}  // namespace flight::mcap::detail
