#include "frames/attitude_arg.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace gnc::frames {
namespace {

[[noreturn]] void fail(std::string_view text, const std::string& why) {
  throw std::invalid_argument("invalid attitude '" + std::string(text) + "': " + why +
                              " (expected +XVV, -XVV or ypr:YAW,PITCH,ROLL in degrees)");
}

double parse_degrees(std::string_view whole, std::string_view field, const char* name) {
  while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
  while (!field.empty() && field.back() == ' ') field.remove_suffix(1);
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (field.empty() || ec != std::errc() || end != field.data() + field.size())
    fail(whole, std::string(name) + " '" + std::string(field) + "' is not a number");
  if (!std::isfinite(value)) fail(whole, std::string(name) + " is not finite");
  return value;
}

std::string format_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

AttitudeTarget parse_attitude(std::string_view text) {
  if (text == "+XVV" || text == "XVV") return {"+XVV", {0.0, 0.0, 0.0}};
  if (text == "-XVV") return {"-XVV", {180.0, 0.0, 0.0}};
  constexpr std::string_view prefix = "ypr:";
  if (text.substr(0, prefix.size()) != prefix) fail(text, "unknown attitude");
  std::string_view rest = text.substr(prefix.size());
  std::vector<std::string_view> fields;
  for (std::size_t pos = 0;;) {
    const std::size_t comma = rest.find(',', pos);
    fields.push_back(rest.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos));
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  if (fields.size() != 3) fail(text, "ypr needs exactly three comma-separated angles");
  YawPitchRollDeg ypr{parse_degrees(text, fields[0], "yaw"), parse_degrees(text, fields[1], "pitch"),
                      parse_degrees(text, fields[2], "roll")};
  if (std::abs(ypr.yaw_deg) > 180.0) fail(text, "yaw must be within [-180, 180] deg");
  if (std::abs(ypr.pitch_deg) > 180.0) fail(text, "pitch must be within [-180, 180] deg");
  if (std::abs(ypr.roll_deg) > 180.0) fail(text, "roll must be within [-180, 180] deg");
  return {"ypr:" + format_number(ypr.yaw_deg) + "," + format_number(ypr.pitch_deg) + "," +
              format_number(ypr.roll_deg),
          ypr};
}

}  // namespace gnc::frames
