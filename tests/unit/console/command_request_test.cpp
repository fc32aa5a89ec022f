// Page command requests into ground/command samples: what the bus can carry is accepted, the rest refused by name.
#include "console/command_request.hpp"

#include <gtest/gtest.h>

namespace gnc::console {
namespace {

using nlohmann::json;

std::string refusal(const json& request) {
  try {
    command_from_request(request, "id-1");
  } catch (const CommandRequestError& e) {
    return e.what();
  }
  return "";
}

TEST(CommandRequest, AManeuverCarriesEveryField) {
  const auto c = command_from_request({{"kind", "maneuver"}, {"to", "ypr:0,160,0"}, {"algorithm", "tcopm"}, {"duration_min", 40},
                                       {"start", "t=3867.6"}, {"accept_ssv", true}},
                                      "console-1");
  EXPECT_EQ(c.command_id().to_string(), "console-1");
  EXPECT_EQ(c.kind(), gnc::GROUND_MANEUVER);
  EXPECT_EQ(c.to_attitude().to_string(), "ypr:0,160,0");
  EXPECT_EQ(c.algorithm().to_string(), "tcopm");
  EXPECT_DOUBLE_EQ(c.duration_min(), 40.0);
  EXPECT_EQ(c.start().to_string(), "t=3867.6");
  EXPECT_TRUE(c.accept_ssv());
}

TEST(CommandRequest, DefaultsAreTheGroundTools) {
  const auto m = command_from_request({{"kind", "maneuver"}, {"to", "-XVV"}, {"duration_min", 93}}, "m");
  EXPECT_EQ(m.algorithm().to_string(), "eigenaxis");
  EXPECT_EQ(m.start().to_string(), "now");
  EXPECT_FALSE(m.accept_ssv());
  const auto h = command_from_request({{"kind", "hold"}}, "h");
  EXPECT_EQ(h.kind(), gnc::GROUND_HOLD);
  EXPECT_EQ(h.to_attitude().size(), 0u);  // the current attitude
  EXPECT_EQ(command_from_request({{"kind", "abort"}}, "a").kind(), gnc::GROUND_ABORT);
  const auto all = command_from_request({{"kind", "ack_alarm"}, {"all", true}}, "k");
  EXPECT_TRUE(all.ack_all());
  const auto one = command_from_request({{"kind", "ack_alarm"}, {"alarm_id", "rate-m-t5070"}}, "k2");
  EXPECT_EQ(one.alarm_id().to_string(), "rate-m-t5070");
  EXPECT_FALSE(one.ack_all());
}

TEST(CommandRequest, RefusalsNameTheField) {
  EXPECT_NE(refusal(json::array()).find("JSON object"), std::string::npos);
  EXPECT_NE(refusal({{"kind", "launch"}}).find("'kind'"), std::string::npos);
  EXPECT_NE(refusal({{"kind", "hold"}, {"speed", 3}}).find("unknown field 'speed'"), std::string::npos);
  EXPECT_NE(refusal({{"kind", "hold"}, {"attitude", "sideways"}}).find("'attitude'"), std::string::npos);
  EXPECT_NE(refusal({{"kind", "hold"}, {"attitude", 12}}).find("must be a string"), std::string::npos);
  EXPECT_NE(refusal({{"kind", "maneuver"}, {"duration_min", 10}}).find("'to' is required"), std::string::npos);
  EXPECT_NE(refusal({{"kind", "maneuver"}, {"to", "+XVV"}}).find("'duration_min'"), std::string::npos);
  EXPECT_NE(refusal({{"kind", "maneuver"}, {"to", "+XVV"}, {"duration_min", 0}}).find("(0, 1440]"), std::string::npos);
  EXPECT_NE(refusal({{"kind", "maneuver"}, {"to", "+XVV"}, {"duration_min", 1e9}}).find("(0, 1440]"), std::string::npos);
  EXPECT_NE(refusal({{"kind", "maneuver"}, {"to", "+XVV"}, {"duration_min", 5}, {"algorithm", "fast"}}).find("'algorithm'"),
            std::string::npos);
  for (const char* start : {"later", "t=", "t=-5", "t=12abc", "t=nan", "t=inf"})
    EXPECT_NE(refusal({{"kind", "maneuver"}, {"to", "+XVV"}, {"duration_min", 5}, {"start", start}}).find("'start'"), std::string::npos)
        << start;
  EXPECT_NE(refusal({{"kind", "maneuver"}, {"to", "+XVV"}, {"duration_min", 5}, {"accept_ssv", "yes"}}).find("true or false"),
            std::string::npos);
  EXPECT_NE(refusal({{"kind", "ack_alarm"}}).find("either"), std::string::npos);
  EXPECT_NE(refusal({{"kind", "ack_alarm"}, {"all", true}, {"alarm_id", "x"}}).find("either"), std::string::npos);
  // Beyond the IDL bound (string<64>) the bus would cut the id: refused instead.
  EXPECT_NE(refusal({{"kind", "ack_alarm"}, {"alarm_id", std::string(65, 'a')}}).find("longer than 64"), std::string::npos);
}

}  // namespace
}  // namespace gnc::console
