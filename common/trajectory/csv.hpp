#pragma once
// The trajectory CSV of docs/design.md §12 (contract). Header, exactly:
// t_s,q_w,q_x,q_y,q_z,w_x,w_y,w_z,tau_x,tau_y,tau_z,r_x,r_y,r_z,v_x,v_y,v_z,sun_x,sun_y,sun_z,sunlit
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <string_view>

#include "trajectory/sample.hpp"

namespace gnc::trajectory {

inline constexpr std::string_view kCsvHeader =
    "t_s,q_w,q_x,q_y,q_z,w_x,w_y,w_z,tau_x,tau_y,tau_z,r_x,r_y,r_z,v_x,v_y,v_z,sun_x,sun_y,sun_z,sunlit";

// "FILE:LINE: what is wrong" — one line an operator can act on.
struct CsvError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class CsvColumns {
  kAll,       // every column must be a finite number
  kSsvOnly,   // only t, q, sun and sunlit are read and checked (docs/design.md §12 `ssv`); others are ignored
};

// Checks: exact header; 21 cells per row; numeric finite cells; unit q (|‖q‖ − 1| ≤ 1e-6) and unit sun
// vector (same tolerance); sunlit 0 or 1; t strictly increasing; at least two samples.
Trajectory read_csv(std::istream& in, std::string_view source_name, CsvColumns columns = CsvColumns::kAll);
Trajectory read_csv_file(const std::string& path, CsvColumns columns = CsvColumns::kAll);

void write_csv(std::ostream& out, const Trajectory& trajectory);
void write_csv_file(const std::string& path, const Trajectory& trajectory);

}  // namespace gnc::trajectory
