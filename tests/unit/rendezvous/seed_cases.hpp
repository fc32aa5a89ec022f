#pragma once
// Shared access to the three ATV seed cases of tests/data/rendezvous.
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <vector>

#include "rendezvous/case_file.hpp"
#include "rendezvous/linear_model.hpp"

namespace gnc::rendezvous::test {

inline std::string data_path(const std::string& file) {
  return std::string(GNC_TEST_DATA_DIR) + "/rendezvous/" + file;
}

inline const std::vector<std::string>& seed_case_files() {
  static const std::vector<std::string> files{"atv_case1_coplanar.json", "atv_case2_coplanar.json",
                                              "atv_case3_noncoplanar.json"};
  return files;
}

inline RendezvousCase load_seed_case(const std::string& file) { return load_case_file(data_path(file)); }

inline nlohmann::json load_seed_json(const std::string& file) {
  std::ifstream in(data_path(file));
  return nlohmann::json::parse(in);
}

// A strategy from the "maneuvers" array of a JSON block (psi_rad, T_mps, N_mps, W_mps).
inline Strategy strategy_from_json(const nlohmann::json& maneuvers) {
  Strategy s;
  for (const auto& m : maneuvers) {
    s.maneuvers.push_back({m.at("psi_rad").get<double>(), m.value("T_mps", 0.0), m.value("N_mps", 0.0),
                           m.value("W_mps", 0.0)});
  }
  return normalized(std::move(s));
}

}  // namespace gnc::rendezvous::test
