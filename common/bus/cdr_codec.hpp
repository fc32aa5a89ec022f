#pragma once
// IDL samples as bytes (their CDR encoding, the one the bus uses), hex-encoded for checkpoints: a service saves
// the samples it must not lose (the last ephemeris tick it stepped to, an accepted command) exactly as they were
// received, with no hand-written field list to keep in step with the IDL.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

namespace gnc::bus {

std::string to_hex(const std::vector<std::uint8_t>& bytes);
// Throws std::invalid_argument for an odd length or a non-hex digit.
std::vector<std::uint8_t> from_hex(const std::string& hex);

// The sample as the bus carries it: encapsulation header, then CDR (what a recording stores).
template <typename T, typename PubSubType>
std::vector<std::uint8_t> encode_bytes(const T& sample) {
  PubSubType type;
  T copy = sample;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&copy)());
  if (!type.serialize(&copy, &payload)) throw std::invalid_argument("cannot serialize sample");
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

template <typename T, typename PubSubType>
std::string encode_sample(const T& sample) {
  return to_hex(encode_bytes<T, PubSubType>(sample));
}

// Throws std::invalid_argument when the bytes are not a valid encoding of T.
template <typename T, typename PubSubType>
T decode_sample(const std::string& hex) {
  const auto bytes = from_hex(hex);
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(bytes.size());
  T out;
  bool ok = false;
  try {
    ok = type.deserialize(&payload, &out);
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("cannot decode sample: ") + e.what());
  }
  if (!ok) throw std::invalid_argument("cannot decode sample");
  return out;
}

}  // namespace gnc::bus
