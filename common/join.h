// Join: a list of names as one string for a message or a table, "theta, thetadot".
//
//   Join({"theta", "thetadot"})     -> "theta, thetadot"
//   Join({}, "(none)")              -> "(none)"
//
// Header-only and free of every dependency, so that the plugin loader, the plugin check and the
// solver (which may not link each other) share it.
#ifndef DIRTREL_COMMON_JOIN_H_
#define DIRTREL_COMMON_JOIN_H_

#include <string>
#include <vector>

namespace dirtrel {

// The items separated by ", "; `if_empty` when there are none.
inline std::string Join(const std::vector<std::string>& items, const std::string& if_empty = "") {
  if (items.empty()) return if_empty;
  std::string out = items.front();
  for (size_t i = 1; i < items.size(); ++i) out += ", " + items[i];
  return out;
}

}  // namespace dirtrel

#endif  // DIRTREL_COMMON_JOIN_H_
