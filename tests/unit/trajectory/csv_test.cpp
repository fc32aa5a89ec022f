#include <gtest/gtest.h>

#include <sstream>

#include "trajectory/csv.hpp"

using namespace gnc;

namespace {

trajectory::Trajectory sample_trajectory() {
  trajectory::Trajectory t;
  for (int k = 0; k < 3; ++k) {
    trajectory::TrajectorySample s;
    s.t_s = 0.1 * k + 1.0 / 3.0;
    s.q_B_I = math::Quat(0.9, 0.1 * k, -0.2, 0.3).normalized();
    s.w_B = {1e-3, -2e-4 * k, 3.14159e-5};
    s.tau_B = {12.5, -0.25, 1e3};
    s.r_I = {6.793e6, -1.0 / 7.0, 42.0};
    s.v_I = {-1.5, 7660.123456789, 0.0};
    s.sun_I = math::Vec3(0.3, 0.4, -0.5).normalized();
    s.sunlit = k != 1;
    t.push_back(s);
  }
  return t;
}

std::string expect_error(const std::string& body, trajectory::CsvColumns cols = trajectory::CsvColumns::kAll) {
  std::istringstream in(body);
  try {
    trajectory::read_csv(in, "f.csv", cols);
  } catch (const trajectory::CsvError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << body;
  return "";
}

const std::string kHeader = std::string(trajectory::kCsvHeader) + "\n";
const std::string kRow0 = "0,1,0,0,0,0,0,0,0,0,0,7e6,0,0,0,7.6e3,0,1,0,0,1\n";
const std::string kRow1 = "1,1,0,0,0,0,0,0,0,0,0,7e6,0,0,0,7.6e3,0,1,0,0,0\n";

}  // namespace

TEST(TrajectoryCsv, RoundTripIsExact) {
  const auto original = sample_trajectory();
  std::stringstream buf;
  trajectory::write_csv(buf, original);
  const auto back = trajectory::read_csv(buf, "mem");
  ASSERT_EQ(back.size(), original.size());
  for (std::size_t k = 0; k < back.size(); ++k) {
    EXPECT_EQ(back[k].t_s, original[k].t_s);
    EXPECT_LT(math::attitude_error_rad(back[k].q_B_I, original[k].q_B_I), 1e-15);
    EXPECT_EQ(back[k].w_B, original[k].w_B);
    EXPECT_EQ(back[k].tau_B, original[k].tau_B);
    EXPECT_EQ(back[k].r_I, original[k].r_I);
    EXPECT_EQ(back[k].v_I, original[k].v_I);
    EXPECT_NEAR((back[k].sun_I - original[k].sun_I).norm(), 0.0, 1e-15);
    EXPECT_EQ(back[k].sunlit, original[k].sunlit);
  }
}

TEST(TrajectoryCsv, ErrorsNameFileLineAndColumn) {
  EXPECT_NE(expect_error("").find("f.csv:1: empty file"), std::string::npos);
  EXPECT_NE(expect_error("t,q\n" + kRow0).find("f.csv:1: wrong header"), std::string::npos);
  EXPECT_NE(expect_error(kHeader + kRow0 + "1,1,abc,0,0,0,0,0,0,0,0,7e6,0,0,0,7.6e3,0,1,0,0,0\n").find("f.csv:3: column q_x: 'abc'"),
            std::string::npos);
  EXPECT_NE(expect_error(kHeader + kRow0 + "1,1,0,0\n").find("f.csv:3: expected 21"), std::string::npos);
  EXPECT_NE(expect_error(kHeader + kRow0 + "1,1,0.5,0,0,0,0,0,0,0,0,7e6,0,0,0,7.6e3,0,1,0,0,0\n").find("f.csv:3: quaternion"),
            std::string::npos);
  EXPECT_NE(expect_error(kHeader + kRow0 + kRow0).find("f.csv:3: t_s"), std::string::npos);
  EXPECT_NE(expect_error(kHeader + kRow0 + "1,1,0,0,0,0,0,0,0,0,0,7e6,0,0,0,7.6e3,0,1,0,0,2\n").find("sunlit must be 0 or 1"),
            std::string::npos);
  EXPECT_NE(expect_error(kHeader + kRow0 + "1,1,0,0,0,0,0,0,0,0,0,7e6,0,0,0,7.6e3,0,2,0,0,0\n").find("sun vector"),
            std::string::npos);
  EXPECT_NE(expect_error(kHeader + kRow0 + "nan,1,0,0,0,0,0,0,0,0,0,7e6,0,0,0,7.6e3,0,1,0,0,0\n").find("not finite"),
            std::string::npos);
  EXPECT_NE(expect_error(kHeader + kRow0).find("at least two samples"), std::string::npos);
  EXPECT_THROW(trajectory::read_csv_file("/nonexistent/x.csv"), trajectory::CsvError);
}

TEST(TrajectoryCsv, SsvModeIgnoresOtherColumns) {
  std::istringstream in(kHeader + "0,1,0,0,0,x,,,,,,,,,,,,1,0,0,1\r\n" + kRow1);
  const auto t = trajectory::read_csv(in, "f.csv", trajectory::CsvColumns::kSsvOnly);
  EXPECT_EQ(t.size(), 2u);
  EXPECT_TRUE(t[0].sunlit);
  EXPECT_FALSE(t[1].sunlit);
  // …but the columns it needs are still checked.
  EXPECT_NE(expect_error(kHeader + kRow0 + "1,1,0,0,0,x,,,,,,,,,,,,1,0,zz,0\n", trajectory::CsvColumns::kSsvOnly).find("sun_z"),
            std::string::npos);
}
