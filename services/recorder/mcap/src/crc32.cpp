#include "mcap/records.hpp"

#include <zlib.h>

namespace flight::mcap {

// zlib's crc32 is the CRC the spec asks for (polynomial 0xEDB88320 reflected, init and final
// xor 0xFFFFFFFF), so a file checks with every MCAP reader.
std::uint32_t crc32(const std::uint8_t* bytes, std::size_t size, std::uint32_t crc) {
  // zlib takes uInt lengths: feed large buffers in pieces.
  while (size > 0) {
    const auto piece = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
    crc = static_cast<std::uint32_t>(::crc32(crc, bytes, piece));
    bytes += piece;
    size -= piece;
  }
  return crc;
}

}  // namespace flight::mcap
