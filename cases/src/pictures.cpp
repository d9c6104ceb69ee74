#include "tptd/cases/pictures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "tptd/cube.h"
#include "tptd/saddles.h"
#include "tptd/text/number.h"
#include "tptd/tptd.h"

namespace tptd::cases {
namespace {

constexpr double kPanel = 245, kScale = 135, kOx = 30, kOy = 215;

struct P2 {
  double u, v;
};
// Cabinet projection: x to the right, z up, y into the picture.
P2 project(const Point3& p, int panel) {
  return {kOx + panel * kPanel + kScale * (p[0] + 0.45 * p[1]),
          kOy - kScale * (p[2] + 0.32 * p[1])};
}
double depth(const Point3& p) {
  return p[1] - 0.2 * p[0] + 0.1 * p[2];
}

struct Tri {
  Point3 a, b, c;
};

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f", x);
  return b;
}

void marching_tet(const std::array<Point3, 4>& p, const std::array<double, 4>& f, double w,
                  std::vector<Tri>& out) {
  std::vector<int> in, outv;
  for (int i = 0; i < 4; ++i) (f[i] > w ? in : outv).push_back(i);
  auto cut = [&](int i, int j) {
    const double t = (w - f[i]) / (f[j] - f[i]);
    return Point3{p[i][0] + t * (p[j][0] - p[i][0]), p[i][1] + t * (p[j][1] - p[i][1]),
                  p[i][2] + t * (p[j][2] - p[i][2])};
  };
  if (in.size() == 1 || in.size() == 3) {
    const auto& lone = in.size() == 1 ? in : outv;
    const auto& rest = in.size() == 1 ? outv : in;
    out.push_back({cut(lone[0], rest[0]), cut(lone[0], rest[1]), cut(lone[0], rest[2])});
  } else if (in.size() == 2) {
    const Point3 a = cut(in[0], outv[0]), b = cut(in[0], outv[1]), c = cut(in[1], outv[1]),
                 d = cut(in[1], outv[0]);
    out.push_back({a, b, c});
    out.push_back({a, c, d});
  }
}

std::string draw_surface(std::vector<Tri> tris, int panel, const char* rgb) {
  std::sort(tris.begin(), tris.end(), [](const Tri& x, const Tri& y) {
    return depth(x.a) + depth(x.b) + depth(x.c) > depth(y.a) + depth(y.b) + depth(y.c);
  });
  std::string s;
  for (const auto& t : tris) {
    const Point3 e1{t.b[0] - t.a[0], t.b[1] - t.a[1], t.b[2] - t.a[2]},
        e2{t.c[0] - t.a[0], t.c[1] - t.a[1], t.c[2] - t.a[2]};
    Point3 n{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
             e1[0] * e2[1] - e1[1] * e2[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len == 0) continue;
    const double shade =
        0.45 + 0.55 * std::fabs((0.3 * n[0] - 0.5 * n[1] + 0.8 * n[2]) / (len * 0.99));
    const P2 a = project(t.a, panel), b = project(t.b, panel), c = project(t.c, panel);
    char col[64];
    int r, g, bl;
    std::sscanf(rgb, "%d,%d,%d", &r, &g, &bl);
    std::snprintf(col, sizeof col, "rgb(%d,%d,%d)", int(r * shade), int(g * shade),
                  int(bl * shade));
    s += "<polygon points=\"" + fmt(a.u) + "," + fmt(a.v) + " " + fmt(b.u) + "," + fmt(b.v) + " " +
         fmt(c.u) + "," + fmt(c.v) + "\" fill=\"" + col + "\" stroke=\"" + col + "\"/>\n";
  }
  return s;
}

std::string line(const Point3& a, const Point3& b, int panel, const char* style) {
  const P2 p = project(a, panel), q = project(b, panel);
  return "<line x1=\"" + fmt(p.u) + "\" y1=\"" + fmt(p.v) + "\" x2=\"" + fmt(q.u) + "\" y2=\"" +
         fmt(q.v) + "\" " + style + "/>\n";
}

std::string cube_edges(int panel, bool back) {
  std::string s;
  for (int e = 0; e < 12; ++e) {
    const auto c = cube_edge(e);
    const bool is_back = corner_position(c[0])[1] == 1 && corner_position(c[1])[1] == 1;
    if (is_back != back) continue;
    s += line(corner_position(c[0]), corner_position(c[1]), panel,
              back ? "stroke=\"#888\" stroke-width=\"1\" stroke-dasharray=\"3,2\""
                   : "stroke=\"#333\" stroke-width=\"1.2\"");
  }
  return s;
}

std::string corners(const Cell& cell, double w, int panel) {
  std::string s;
  for (int k = 0; k < 8; ++k) {
    const P2 p = project(corner_position(k), panel);
    const bool up = cell.values[k] > w;
    s += "<circle cx=\"" + fmt(p.u) + "\" cy=\"" + fmt(p.v) + "\" r=\"4.5\" fill=\"" +
         (up ? "#d33" : "#36c") + "\" stroke=\"#000\" stroke-width=\"0.6\"/>\n";
    s += "<text x=\"" + fmt(p.u + 6) + "\" y=\"" + fmt(p.v - 5) +
         "\" font-size=\"9\" font-family=\"sans-serif\">" + std::to_string(k) + ": " +
         text::format_double_fixed(cell.values[k]) + "</text>\n";
  }
  return s;
}

}  // namespace

std::string cell_svg(const Cell& cell, double w, const std::string& title) {
  const CellSaddles sad = cell_saddles(cell);
  const Decomposition d = decompose_tptd(cell);
  std::string s =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"750\" height=\"260\" viewBox=\"0 0 750 "
      "260\">\n"
      "<rect width=\"750\" height=\"260\" fill=\"#fff\"/>\n";
  s += "<text x=\"8\" y=\"14\" font-size=\"11\" font-family=\"sans-serif\">" + title +
       " (isovalue " + text::format_double_fixed(w) + "; red: above, blue: below)</text>\n";
  const char* captions[3] = {"cube, saddles, TPTD tets", "PL isosurface (TPTD)",
                             "trilinear isosurface"};
  for (int panel = 0; panel < 3; ++panel)
    s += "<text x=\"" + fmt(kOx + panel * kPanel) +
         "\" y=\"252\" font-size=\"10\" font-family=\"sans-serif\">" + captions[panel] +
         "</text>\n";
  // Panel 0: TPTD tets' edges, saddles.
  s += cube_edges(0, true);
  std::vector<std::pair<int, int>> edges;
  for (const auto& t : d.tets)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) edges.push_back({std::min(t[i], t[j]), std::max(t[i], t[j])});
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (const auto& [a, b] : edges) {
    if (a < 8 && b < 8 && __builtin_popcount(unsigned(a ^ b)) == 1)
      continue;  // cube edges drawn apart
    s += line(d.vertices[a].position, d.vertices[b].position, 0,
              "stroke=\"#9a9\" stroke-width=\"0.6\"");
  }
  s += cube_edges(0, false);
  for (int f = 0; f < 6; ++f)
    if (sad.face[f].inside()) {
      const P2 p = project(sad.face[f].position, 0);
      s += "<rect x=\"" + fmt(p.u - 3.5) + "\" y=\"" + fmt(p.v - 3.5) +
           "\" width=\"7\" height=\"7\" fill=\"#2a2\"/>\n";
    }
  for (int b = 0; b < sad.body.count; ++b) {
    const P2 p = project(sad.body.position[b], 0);
    s += "<polygon points=\"" + fmt(p.u) + "," + fmt(p.v - 5) + " " + fmt(p.u + 5) + "," +
         fmt(p.v) + " " + fmt(p.u) + "," + fmt(p.v + 5) + " " + fmt(p.u - 5) + "," + fmt(p.v) +
         "\" fill=\"#f90\" stroke=\"#000\" stroke-width=\"0.5\"/>\n";
  }
  s += corners(cell, w, 0);
  // Panel 1: PL isosurface of the TPTD decomposition.
  std::vector<Tri> pl;
  for (const auto& t : d.tets)
    marching_tet({d.vertices[t[0]].position, d.vertices[t[1]].position, d.vertices[t[2]].position,
                  d.vertices[t[3]].position},
                 {d.vertices[t[0]].value, d.vertices[t[1]].value, d.vertices[t[2]].value,
                  d.vertices[t[3]].value},
                 w, pl);
  s += cube_edges(1, true) + draw_surface(pl, 1, "120,170,230") + cube_edges(1, false) +
       corners(cell, w, 1);
  // Panel 2: trilinear isosurface, marching tets on an n^3 Kuhn grid.
  const int n = 5;
  std::vector<Tri> tri;
  auto gp = [&](int i, int j, int k) {
    return Point3{double(i) / n, double(j) / n, double(k) / n};
  };
  const int kuhn[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7},
                          {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        std::array<Point3, 8> c;
        std::array<double, 8> v;
        for (int q = 0; q < 8; ++q) {
          c[q] = gp(i + (q & 1), j + ((q >> 1) & 1), k + ((q >> 2) & 1));
          v[q] = trilinear_value(cell, c[q]);
        }
        for (const auto& t : kuhn)
          marching_tet({c[t[0]], c[t[1]], c[t[2]], c[t[3]]}, {v[t[0]], v[t[1]], v[t[2]], v[t[3]]},
                       w, tri);
      }
  s += cube_edges(2, true) + draw_surface(tri, 2, "230,160,110") + cube_edges(2, false) +
       corners(cell, w, 2);
  return s + "</svg>\n";
}

}  // namespace tptd::cases
