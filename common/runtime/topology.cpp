#include "runtime/topology.hpp"

#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

#include "paths/data_dir.hpp"

namespace gnc::runtime {
namespace {

using nlohmann::json;

std::set<std::string> topic_list(const json& doc, const std::string& where, const std::set<std::string>& topics) {
  if (!doc.is_array()) throw TopologyError(where + ": must be a list of topic names");
  std::set<std::string> out;
  for (const auto& t : doc) {
    if (!t.is_string()) throw TopologyError(where + ": must be a list of topic names");
    const auto name = t.get<std::string>();
    if (!topics.count(name)) throw TopologyError(where + ": unknown topic '" + name + "'");
    out.insert(name);
  }
  return out;
}

std::vector<std::string> name_list(const json& doc, const std::string& where) {
  if (!doc.is_array()) throw TopologyError(where + ": must be a list of participant names");
  std::vector<std::string> out;
  for (const auto& n : doc) {
    if (!n.is_string()) throw TopologyError(where + ": must be a list of participant names");
    out.push_back(n.get<std::string>());
  }
  return out;
}

}  // namespace

const ParticipantTopology& Topology::of(const std::string& participant) const {
  const auto it = participants.find(participant);
  if (it == participants.end()) throw TopologyError("topology has no participant '" + participant + "'");
  return it->second;
}

std::set<std::string> Topology::services_reading(const std::string& topic) const {
  std::set<std::string> out;
  for (const auto& [name, p] : participants)
    if (name != "gnc-ground" && !p.observer && p.reads.contains(topic)) out.insert(name);
  return out;
}

std::set<std::string> Topology::observers_reading(const std::string& topic) const {
  std::set<std::string> out;
  for (const auto& [name, p] : participants)
    if (p.observer && p.reads.contains(topic)) out.insert(name);
  return out;
}

std::string default_topology_path() {
  return paths::data_file("GNC_TOPOLOGY", "graph/topology.json");
}

Topology load_topology(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TopologyError(path + ": cannot open topology file");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    throw TopologyError(path + ": invalid JSON: " + e.what());
  }
  if (!doc.is_object() || !doc.contains("topics") || !doc.contains("participants") || !doc["topics"].is_object() ||
      !doc["participants"].is_object())
    throw TopologyError(path + ": needs objects 'topics' and 'participants'");
  Topology t;
  for (const auto& [name, _] : doc["topics"].items()) t.topics.insert(name);
  for (const auto& [name, p] : doc["participants"].items()) {
    const std::string where = path + ": participants." + name;
    if (!p.is_object()) throw TopologyError(where + ": must be an object");
    for (const auto& [key, _] : p.items())
      if (key != "reads" && key != "writes" && key != "lockstep" && key != "observer") throw TopologyError(where + ": unknown key '" + key + "'");
    ParticipantTopology pt;
    pt.reads = topic_list(p.value("reads", json::array()), where + ".reads", t.topics);
    pt.writes = topic_list(p.value("writes", json::array()), where + ".writes", t.topics);
    if (p.contains("observer")) {
      if (!p["observer"].is_boolean()) throw TopologyError(where + ".observer: must be true or false");
      pt.observer = p["observer"].get<bool>();
    }
    if (p.contains("lockstep")) {
      const auto& l = p["lockstep"];
      if (!l.is_object()) throw TopologyError(where + ".lockstep: must be an object");
      pt.lockstep_required = name_list(l.value("required", json::array()), where + ".lockstep.required");
      pt.lockstep_optional = name_list(l.value("optional", json::array()), where + ".lockstep.optional");
      const auto paced = l.value("paced_by", json::object());
      if (!paced.is_object()) throw TopologyError(where + ".lockstep.paced_by: must be an object {observer: ticks}");
      for (const auto& [observer, ticks] : paced.items()) {
        if (!ticks.is_number_unsigned() || ticks.get<std::uint64_t>() == 0)
          throw TopologyError(where + ".lockstep.paced_by." + observer + ": must be a positive number of ticks");
        pt.lockstep_paced_by[observer] = ticks.get<std::uint64_t>();
      }
    }
    t.participants.emplace(name, std::move(pt));
  }
  if (doc.contains("replay")) {
    const auto& r = doc["replay"];
    const std::string where = path + ": replay.domains";
    if (!r.is_object() || !r.contains("domains") || !r["domains"].is_object() || !r["domains"].value("min", json()).is_number_integer() ||
        !r["domains"].value("max", json()).is_number_integer())
      throw TopologyError(where + ": needs integers 'min' and 'max'");
    t.replay_domain_min = r["domains"]["min"].get<int>();
    t.replay_domain_max = r["domains"]["max"].get<int>();
    if (t.replay_domain_min > t.replay_domain_max || t.replay_domain_min < 0 || t.replay_domain_max > 200)
      throw TopologyError(where + ": min <= max within [0, 200] required");
  }
  for (const auto& [name, p] : t.participants)
    for (const auto& [observer, _] : p.lockstep_paced_by) {
      const auto it = t.participants.find(observer);
      if (it == t.participants.end() || !it->second.observer || !it->second.writes.count("system/health"))
        throw TopologyError(path + ": participants." + name + ".lockstep.paced_by names '" + observer +
                            "', not an observer writing system/health");
      if (!p.reads.count("system/health"))
        throw TopologyError(path + ": participants." + name + ".lockstep.paced_by needs it to read system/health");
    }
  for (const auto& [name, p] : t.participants)
    for (const auto* peers : {&p.lockstep_required, &p.lockstep_optional})
      for (const auto& peer : *peers)
        if (!t.participants.count(peer))
          throw TopologyError(path + ": participants." + name + ".lockstep names unknown participant '" + peer + "'");
  return t;
}

}  // namespace gnc::runtime
