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

// The text between commas, empty items kept; nothing for an empty text.
inline std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    out.push_back(text.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace dirtrel

#endif  // DIRTREL_COMMON_SPLIT_LIST_H_
