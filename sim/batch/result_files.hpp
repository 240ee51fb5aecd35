// The file handling shared by batches and tournaments: an output folder, a whole file
// written at once, and a results file of JSON lines read back after a kill.
#pragma once

#include <string>

namespace spotkick::sim {

/// Creates DIR (and its parents); throws InputError naming it when it cannot.
void make_output_dir(const std::string& dir);

/// Writes TEXT to PATH whole; a failure names the path and the reason.
void write_file(const std::string& path, const std::string& text);

/// Writes TEXT to PATH.tmp and renames it over PATH, so a kill leaves one or the other.
void replace_file(const std::string& path, const std::string& text);

/// The whole lines of PATH ("" when it does not exist), after cutting a torn last line off
/// the file itself (a run killed mid-write); throws InputError when it cannot.
std::string read_whole_lines(const std::string& path);

}  // namespace spotkick::sim
