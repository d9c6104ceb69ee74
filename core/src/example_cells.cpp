#include "tptd/example_cells.h"

namespace tptd {

std::span<const ExampleCell> example_cells() {
  static const ExampleCell cells[] = {
      {"i: no saddles", {{-7, -5, -8, -2, -6, -2, -3, 3}}},
      {"ii: 1 face saddle", {{-2, 9, 4, 8, -9, -7, -4, 9}}},
      {"ii: 2 face saddles", {{-6, -1, 7, -5, -9, 1, 3, 8}}},
      {"ii: 3 face saddles", {{8, -3, -3, 1, 5, 3, 4, -7}}},
      {"ii: 4 face saddles", {{-7, 7, 6, -2, -2, 1, -6, 3}}},
      {"ii: critical point on a plateau edge, tie broken", {{8, -9, 2, -7, 7, -7, 7, 8}}},
      {"iii: body saddle, 1 face saddle (from a tie)", {{0, 0, 3, -1, -6, 8, -9, -3}}},
      {"iii: body saddle, 2 face saddles (one from a tie)", {{0, 6, 0, -5, -7, -6, 2, 3}}},
      {"iii: body saddle, 2 face saddles", {{-4, -7, -7, 0, -9, -8, 3, 8}}},
      {"iii: body saddle, 3 face saddles", {{3, 0, 2, -8, -7, 5, 9, -8}}},
      {"iii: body saddle, 4 face saddles", {{-5, -5, -7, -1, -6, 0, 0, -3}}},
      {"iv: 6 face saddles, no body saddle", {{-9, 5, 1, -9, 3, -7, 0, 6}}},
      {"v: 6 face saddles, 1 body saddle", {{9, -5, 6, 9, 4, 9, 8, 1}}},
      {"v: 6 face saddles, 2 body saddles", {{7, -4, -1, 5, -8, 0, 8, -8}}},
      {"iv: diamond does not tile (fallback)", {{2, -6, -8, 6, -2, -1, 9, -3}}},
      {"v: 2 body saddles, one next to a face", {{0, -6, -7, 7, -6, -5, 7, -9}}},
      {"v: 1 body saddle, free quads flipped to tile", {{-3, 2, -1, -9, 2, 1, -3, 4}}},
      {"iv: diamond does not tile, corner stars + cone match it", {{-1, -6, -7, 0, -4, -1, 9, -2}}},
      {"iv: diamond does not tile, stars + corner cone match it",
       {{8.9, -2.7, -2.2, -1.3, -3.7, -2.3, 2.1, -8.4}}},
      {"iv: diamond does not tile, corner pair + relinked stars",
       {{-6.2, -1.8, -5.5, -5.6, -1.6, -3, -9.5, 8.4}}},
      {"v: symmetric, no two-pyramid choice tiles (fallback)", {{1, 5, 5, -7, 5, -7, -7, -1}}},
  };
  return cells;
}

}  // namespace tptd
