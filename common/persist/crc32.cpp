#include "persist/crc32.hpp"

#include <zlib.h>

#include <algorithm>

namespace gnc::persist {

std::uint32_t crc32(std::string_view bytes) {
  // zlib's CRC-32 is this polynomial, several bytes per step: a control-rate checkpoint is CRC'd every tick.
  uLong c = ::crc32(0L, Z_NULL, 0);
  const auto* data = reinterpret_cast<const Bytef*>(bytes.data());
  std::size_t left = bytes.size();
  while (left > 0) {  // uInt is 32 bits wide: feed huge inputs in pieces
    const auto n = static_cast<uInt>(std::min<std::size_t>(left, 1u << 30));
    c = ::crc32(c, data, n);
    data += n;
    left -= n;
  }
  return static_cast<std::uint32_t>(c);
}

}  // namespace gnc::persist
