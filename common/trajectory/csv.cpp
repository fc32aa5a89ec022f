#include "trajectory/csv.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <vector>

namespace gnc::trajectory {
namespace {

constexpr std::size_t kColumns = 21;
constexpr double kUnitTolerance = 1e-6;

[[noreturn]] void fail(std::string_view source, std::size_t line, const std::string& what) {
  throw CsvError(std::string(source) + ":" + std::to_string(line) + ": " + what);
}

std::string column_name(std::size_t index) {
  std::size_t start = 0;
  for (std::size_t i = 0; i < index; ++i) start = kCsvHeader.find(',', start) + 1;
  const std::size_t end = kCsvHeader.find(',', start);
  return std::string(kCsvHeader.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
}

bool is_ssv_column(std::size_t c) { return c <= 4 || c >= 17; }

}  // namespace

Trajectory read_csv(std::istream& in, std::string_view source, CsvColumns columns) {
  std::string line;
  std::size_t line_no = 0;
  if (!std::getline(in, line)) fail(source, 1, "empty file (expected header: " + std::string(kCsvHeader) + ")");
  ++line_no;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kCsvHeader) fail(source, line_no, "wrong header (expected: " + std::string(kCsvHeader) + ")");

  Trajectory out;
  std::array<double, kColumns> v{};
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;  // blank lines carry nothing
    const auto commas = static_cast<std::size_t>(std::count(line.begin(), line.end(), ','));
    if (commas != kColumns - 1)
      fail(source, line_no, "expected " + std::to_string(kColumns) + " comma-separated cells, found " +
                                std::to_string(commas + 1));
    std::size_t start = 0;
    for (std::size_t c = 0; c < kColumns; ++c) {
      const std::size_t comma = line.find(',', start);
      const std::size_t end = comma == std::string::npos ? line.size() : comma;
      v[c] = 0.0;
      if (columns == CsvColumns::kAll || is_ssv_column(c)) {
        std::string_view cell(line.data() + start, end - start);
        while (!cell.empty() && (cell.front() == ' ' || cell.front() == '\t')) cell.remove_prefix(1);
        while (!cell.empty() && (cell.back() == ' ' || cell.back() == '\t')) cell.remove_suffix(1);
        if (!cell.empty() && cell.front() == '+') cell.remove_prefix(1);
        double value = 0.0;
        const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
        if (cell.empty() || ec != std::errc() || ptr != cell.data() + cell.size())
          fail(source, line_no, "column " + column_name(c) + ": '" + std::string(cell) + "' is not a number");
        if (!std::isfinite(value)) fail(source, line_no, "column " + column_name(c) + " is not finite");
        v[c] = value;
      }
      start = end + 1;
    }
    TrajectorySample s;
    s.t_s = v[0];
    const double q_norm = std::sqrt(v[1] * v[1] + v[2] * v[2] + v[3] * v[3] + v[4] * v[4]);
    if (std::abs(q_norm - 1.0) > kUnitTolerance)
      fail(source, line_no, "quaternion (q_w,q_x,q_y,q_z) is not unit: norm " + std::to_string(q_norm));
    s.q_B_I = math::Quat(v[1], v[2], v[3], v[4]).normalized();
    s.w_B = {v[5], v[6], v[7]};
    s.tau_B = {v[8], v[9], v[10]};
    s.r_I = {v[11], v[12], v[13]};
    s.v_I = {v[14], v[15], v[16]};
    const math::Vec3 sun(v[17], v[18], v[19]);
    if (std::abs(sun.norm() - 1.0) > kUnitTolerance)
      fail(source, line_no, "sun vector (sun_x,sun_y,sun_z) is not unit: norm " + std::to_string(sun.norm()));
    s.sun_I = sun.normalized();
    if (v[20] != 0.0 && v[20] != 1.0) fail(source, line_no, "column sunlit must be 0 or 1");
    s.sunlit = v[20] == 1.0;
    if (!out.empty() && !(s.t_s > out.back().t_s))
      fail(source, line_no, "t_s " + std::to_string(s.t_s) + " does not increase strictly (previous " +
                                std::to_string(out.back().t_s) + ")");
    out.push_back(s);
  }
  if (in.bad()) fail(source, line_no, "read error");
  if (out.size() < 2) fail(source, line_no, "need at least two samples, found " + std::to_string(out.size()));
  return out;
}

Trajectory read_csv_file(const std::string& path, CsvColumns columns) {
  std::ifstream in(path);
  if (!in) throw CsvError(path + ": cannot open for reading");
  return read_csv(in, path, columns);
}

void write_csv(std::ostream& out, const Trajectory& trajectory) {
  out << kCsvHeader << '\n';
  char buf[64];
  const auto put = [&](double x, bool last = false) {
    const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, x);  // shortest round-trip form
    out.write(buf, ptr - buf);
    out.put(last ? '\n' : ',');
    (void)ec;
  };
  for (const auto& s : trajectory) {
    const math::Quat q = math::canonical(s.q_B_I);
    put(s.t_s);
    put(q.w()), put(q.x()), put(q.y()), put(q.z());
    for (const math::Vec3* vec : {&s.w_B, &s.tau_B, &s.r_I, &s.v_I, &s.sun_I}) put(vec->x()), put(vec->y()), put(vec->z());
    out << (s.sunlit ? '1' : '0') << '\n';
  }
}

void write_csv_file(const std::string& path, const Trajectory& trajectory) {
  std::ofstream out(path);
  if (!out) throw CsvError(path + ": cannot open for writing");
  write_csv(out, trajectory);
  if (!out) throw CsvError(path + ": write failed");
}

}  // namespace gnc::trajectory
