// SPDX-License-Identifier: Apache-2.0
// Diagnostics: configuration errors and warnings that name file, line, column and key path.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace pawprint {

struct Diagnostic {
  enum class Severity { error, warning };
  Severity severity = Severity::error;
  std::string file;      ///< path as given to the loader
  int line = 0;          ///< 1-based; 0 when unknown
  int column = 0;        ///< 1-based; 0 when unknown
  std::string key_path;  ///< e.g. "pipeline.detection.params.k_px"; empty at file level
  std::string message;

  /// "FILE:LINE:COL: error: key.path: message" (compiler style).
  std::string to_string() const;
};

/// Collects every diagnostic of one load so that all of them are reported at once.
class Diagnostics {
 public:
  void add(Diagnostic d) { items_.push_back(std::move(d)); }
  const std::vector<Diagnostic>& items() const { return items_; }
  bool has_errors() const;
  std::size_t error_count() const;
  /// All diagnostics, one per line, in the order they were found.
  std::string to_string() const;

 private:
  std::vector<Diagnostic> items_;
};

/// Levenshtein edit distance (used for "did you mean" suggestions).
std::size_t edit_distance(std::string_view a, std::string_view b);
/// The candidate closest to `word` if it is close enough to be a plausible typo, else "".
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);
/// "a, b, c" from a list.
std::string join(const std::vector<std::string>& items, std::string_view separator = ", ");

}  // namespace pawprint
