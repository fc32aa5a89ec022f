#pragma once
// CRC-32 (IEEE 802.3, reflected 0xEDB88320): detects torn or bit-flipped checkpoint payloads.
#include <cstdint>
#include <string_view>

namespace gnc::persist {

std::uint32_t crc32(std::string_view bytes);

}  // namespace gnc::persist
