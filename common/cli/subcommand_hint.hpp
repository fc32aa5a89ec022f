#pragma once
// A mistyped subcommand: CLI11 says only "A subcommand is required". This finds the word the user meant as the
// subcommand and names it, with the closest real subcommand ("did you mean 'maneuver'?") and the list.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace gnc::cli {

// Edit distance (insertions, deletions, substitutions, adjacent transpositions), case-sensitive.
std::size_t edit_distance(const std::string& a, const std::string& b);

// The first word of args (argv without the program name) that is neither an option nor an option's value, when
// it names no subcommand of app: the error to print instead of CLI11's. Empty when every word is known.
std::optional<std::string> unknown_subcommand(const CLI::App& app, const std::vector<std::string>& args);

}  // namespace gnc::cli
