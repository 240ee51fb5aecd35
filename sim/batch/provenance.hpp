// Provenance of results: what an episode line was computed from. Every line of
// episodes.jsonl and every summary.json carries it, so a resume cannot append episodes of
// another experiment (other seed, edited inputs, other code) to a results folder and stats
// cannot merge them unnoticed.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace spotkick::sim {

struct EpisodeModel;
struct EpisodeRecord;

struct Provenance {
  std::uint64_t batch_seed = 0;
  std::string spotkick;  ///< the program's version
  std::string git;       ///< `git describe --always --dirty` of its source tree
  /// (role, SHA-256) of every resolved input, in a fixed order: scenario, colors,
  /// behavior, urdf, motions (a digest over the folder's motion files).
  std::vector<std::pair<std::string, std::string>> inputs;
};

/// The provenance of MODEL's episodes in a batch seeded with BATCH_SEED (hashes its files).
Provenance provenance_of(const EpisodeModel& model, std::uint64_t batch_seed);

nlohmann::ordered_json provenance_to_json(const Provenance& p);

/// Reads the "provenance" member of an episode line; throws InputError (naming SOURCE and
/// LINE_NO) when it is absent (a line of an older spotkick) or malformed.
Provenance provenance_from_line(const nlohmann::ordered_json& line, const std::string& source,
                                int line_no);

/// What differs between RECORDED and NOW, one phrase each ("batch seed 1, now 2", "the
/// colors file (sha256 1a2b3c4d..., now 5e6f7a8b...)"); empty when they agree. With
/// SAME_SCENARIO false only what every scenario of one experiment shares is compared (batch
/// seed and code), since other scenarios have other files.
std::vector<std::string> provenance_differences(const Provenance& recorded, const Provenance& now,
                                                bool same_scenario = true);

/// Throws InputError when RECORDS mix experiments: within a scenario every line must have
/// the same provenance, across scenarios the same batch seed and code. Names the first
/// line that differs, what differs, and the line it differs from.
void check_one_experiment(const std::vector<EpisodeRecord>& records);

/// "a; b; c".
std::string join(const std::vector<std::string>& parts, const std::string& sep = "; ");

}  // namespace spotkick::sim
