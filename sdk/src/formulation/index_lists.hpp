// Lists of variable indices for the terms: a run of consecutive variables, and runs joined.
#pragma once
#include <initializer_list>
#include <vector>

namespace poise::formulation {

inline std::vector<int> range(int first, int n) {
  std::vector<int> v(n);
  for (int i = 0; i < n; ++i) v[i] = first + i;
  return v;
}

inline std::vector<int> concat(std::initializer_list<std::vector<int>> parts) {
  std::vector<int> v;
  for (const auto& p : parts) v.insert(v.end(), p.begin(), p.end());
  return v;
}

}  // namespace poise::formulation
