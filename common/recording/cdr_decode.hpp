#pragma once
// A recorded sample back into its IDL type with Fast CDR alone (no DDS participant, no type support library):
// the bytes are the encapsulation header the bus writes (RTPS CDR_BE or CDR_LE) followed by the CDR body.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

namespace gnc::recording {

// Throws std::invalid_argument when the bytes are not a complete encoding of T.
template <typename T>
T decode_cdr(const std::vector<std::uint8_t>& bytes) {
  std::vector<char> copy(bytes.begin(), bytes.end());  // Fast CDR reads through a non-const buffer
  eprosima::fastcdr::FastBuffer buffer(copy.data(), copy.size());
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  T out;
  try {
    cdr.read_encapsulation();
    out.deserialize(cdr);
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("cannot decode a recorded sample: ") + e.what());
  }
  return out;
}

}  // namespace gnc::recording
