// SplitList: a comma-separated list as its items, the inverse of Join (join.h) for lists
// given on a command line.
//
//   SplitList("a,b,,c")  -> {"a", "b", "", "c"}
//   SplitList("")        -> {}
//
// Header-only and free of every dependency, like join.h.
#ifndef DIRTREL_COMMON_SPLIT_LIST_H_
#define DIRTREL_COMMON_SPLIT_LIST_H_

#include <string>
#include <vector>

namespace dirtrel {

// The text between separators (commas unless said otherwise), empty items kept; nothing for an
// empty text. SplitList("mu:0:0.5", ':') -> {"mu", "0", "0.5"}.
inline std::vector<std::string> SplitList(const std::string& text, char separator = ',') {
  std::vector<std::string> out;
  if (text.empty()) return out;
  size_t start = 0;
  while (true) {
    const size_t at = text.find(separator, start);
    out.push_back(text.substr(start, at == std::string::npos ? at : at - start));
    if (at == std::string::npos) break;
    start = at + 1;
  }
  return out;
}

}  // namespace dirtrel

#endif  // DIRTREL_COMMON_SPLIT_LIST_H_
