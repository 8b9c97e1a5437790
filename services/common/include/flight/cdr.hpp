#pragma once
// Plain CDR (XCDR1, little endian) for the generated message types: the encoding that
// Fast DDS 2.9 and Cyclone DDS 0.10 use for @final types. Alignment of a primitive is its
// size, counted from the end of the 4-byte encapsulation header; strings are a uint32
// length that counts the terminating NUL, the characters and the NUL.

#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace flight::cdr {

// Encapsulation identifier CDR_LE followed by two option bytes.
inline constexpr std::uint8_t encapsulation_header[4] = {0x00, 0x01, 0x00, 0x00};

class DecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Writer {
 public:
  explicit Writer(std::vector<std::uint8_t>& buffer) : buffer_(buffer) {
    buffer_.assign(std::begin(encapsulation_header), std::end(encapsulation_header));
  }

  template <class T>
  void primitive(T value) {
    static_assert(std::is_arithmetic_v<T>);
    align(sizeof(T));
    const std::size_t at = buffer_.size();
    buffer_.resize(at + sizeof(T));
    if constexpr (std::is_same_v<T, bool>) {
      buffer_[at] = value ? 1 : 0;
    } else {
      std::memcpy(buffer_.data() + at, &value, sizeof(T));  // the hosts we build for are little endian
    }
  }

  void string(const std::string& value, std::size_t bound, const char* field) {
    if (value.size() > bound)
      throw std::length_error(std::string(field) + ": string of " + std::to_string(value.size()) +
                              " characters exceeds its IDL bound of " + std::to_string(bound));
    primitive(static_cast<std::uint32_t>(value.size() + 1));
    buffer_.insert(buffer_.end(), value.begin(), value.end());
    buffer_.push_back(0);
  }

 private:
  void align(std::size_t size) {
    const std::size_t body = buffer_.size() - 4;
    buffer_.resize(buffer_.size() + (size - body % size) % size, 0);
  }
  std::vector<std::uint8_t>& buffer_;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {
    if (bytes_.size() < 4) throw DecodeError("CDR message shorter than its encapsulation header");
    if (bytes_[0] != 0x00 || bytes_[1] != 0x01)
      throw DecodeError("unsupported CDR encapsulation (only plain little-endian CDR is read)");
    at_ = 4;
  }

  template <class T>
  void primitive(T& value) {
    static_assert(std::is_arithmetic_v<T>);
    align(sizeof(T));
    need(sizeof(T));
    if constexpr (std::is_same_v<T, bool>) {
      value = bytes_[at_] != 0;
    } else {
      std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    }
    at_ += sizeof(T);
  }

  void string(std::string& value, std::size_t bound, const char* field) {
    std::uint32_t length = 0;
    primitive(length);
    if (length == 0 || length - 1 > bound)
      throw DecodeError(std::string(field) + ": string length " + std::to_string(length) +
                        " outside its IDL bound " + std::to_string(bound));
    need(length);
    value.assign(reinterpret_cast<const char*>(bytes_.data() + at_), length - 1);
    at_ += length;
  }

 private:
  void align(std::size_t size) { at_ += (size - (at_ - 4) % size) % size; }
  void need(std::size_t size) const {
    if (at_ + size > bytes_.size())
      throw DecodeError("CDR message truncated: needs " + std::to_string(at_ + size) +
                        " bytes, has " + std::to_string(bytes_.size()));
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
};

// encode/decode for any generated type (cdr_write/cdr_read are found by argument lookup).
template <class T>
std::vector<std::uint8_t> encode(const T& message) {
  std::vector<std::uint8_t> bytes;
  Writer out(bytes);
  cdr_write(out, message);
  return bytes;
}

template <class T>
T decode(std::span<const std::uint8_t> bytes) {
  T message{};
  Reader in(bytes);
  cdr_read(in, message);
  return message;
}

}  // namespace flight::cdr
