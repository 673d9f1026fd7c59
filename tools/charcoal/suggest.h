// tools/charcoal/suggest.h — "did you mean": the known name nearest a mistyped one.
#pragma once

#include <string>
#include <vector>

namespace charcoal::tools {

// The candidate closest to `word` by edit distance (insertions, deletions, substitutions and swaps of
// neighbours), when it is close enough to be a typo: at most 1 edit for words up to 4 letters, 2 up to 8,
// 3 beyond; else empty.
std::string closestName(const std::string& word, const std::vector<std::string>& candidates);

// " (did you mean X?)" or empty: for the end of an error message.
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates,
                       const std::string& prefix = "");

} // namespace charcoal::tools
