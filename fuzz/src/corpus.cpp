#include "tptd/fuzz/corpus.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tptd/cases/text.h"
#include "tptd/io/atomic_file.h"
#include "tptd/text/number.h"

namespace tptd::fuzz {
namespace {

namespace fs = std::filesystem;

std::string values_line(const Cell& c) {
  return cases::values_text(c);
}

double parse_double(const std::string& s, int line) {
  double v = 0;
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  const auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e)
    throw std::runtime_error("line " + std::to_string(line) + ": not a number: '" + s + "'");
  return v;
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> w;
  for (std::string t; is >> t;) w.push_back(t);
  return w;
}

Cell parse_cell(const std::string& rest, int line) {
  const auto w = words(rest);
  if (w.size() != 8)
    throw std::runtime_error("line " + std::to_string(line) + ": expected 8 values");
  Cell c;
  for (int k = 0; k < 8; ++k) c.values[size_t(k)] = parse_double(w[size_t(k)], line);
  return c;
}

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char ch : s) h = (h ^ ch) * 0x100000001b3ull;
  return h;
}

}  // namespace

std::string to_text(const CorpusEntry& e) {
  std::ostringstream os;
  os << "# tptd fuzz corpus entry (docs/fuzzing.md), replayed by ctest (fuzz tests, Corpus.*) and "
        "by\n"
        "# `tptd fuzz --replay FILE`. status open: the failure must reproduce exactly as recorded "
        "(kind,\n"
        "# intervals, isovalues); once core is fixed and the cell certifies, the replay fails: "
        "change\n"
        "# the line to \"status fixed\" (then it must certify for good).\n";
  os << "scheme " << to_string(e.scheme) << "\n";
  os << "values " << values_line(e.cell) << "\n";
  if (!e.intervals.empty()) {
    os << "intervals";
    for (int j : e.intervals) os << " " << j;
    os << "\n";
  }
  if (!e.isovalues.empty()) {
    os << "isovalues";
    for (double w : e.isovalues) os << " " << text::format_double_fixed(w);
    os << "\n";
  }
  os << "kind " << cases::to_string(e.kind) << "\n";
  os << "status " << e.status << "\n";
  if (!e.finding.empty()) os << "finding " << e.finding << "\n";
  if (!e.from.empty()) os << "from " << e.from << "\n";
  if (e.original) os << "original " << values_line(*e.original) << "\n";
  if (!e.note.empty()) {
    std::string n = e.note;
    std::replace(n.begin(), n.end(), '\n', ' ');
    os << "note " << n << "\n";
  }
  return os.str();
}

CorpusEntry parse_entry(const std::string& text) {
  CorpusEntry e;
  std::istringstream is(text);
  std::string line;
  int no = 0;
  bool have_scheme = false, have_values = false, have_kind = false;
  while (std::getline(is, line)) {
    ++no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const auto sp = line.find(' ');
    const std::string key = line.substr(0, sp);
    const std::string rest = sp == std::string::npos ? "" : line.substr(sp + 1);
    if (key == "scheme") {
      if (!parse_scheme(rest, e.scheme) ||
          !(e.scheme == Scheme::tptd || e.scheme == Scheme::std_single || e.scheme == Scheme::ctd))
        throw std::runtime_error("line " + std::to_string(no) +
                                 ": scheme must be tptd, std or ctd");
      have_scheme = true;
    } else if (key == "values") {
      e.cell = parse_cell(rest, no);
      have_values = true;
    } else if (key == "original") {
      e.original = parse_cell(rest, no);
    } else if (key == "intervals") {
      for (const auto& w : words(rest)) e.intervals.push_back(int(parse_double(w, no)));
    } else if (key == "isovalues") {
      for (const auto& w : words(rest)) e.isovalues.push_back(parse_double(w, no));
    } else if (key == "kind") {
      if (!cases::parse_check_kind(rest, e.kind))
        throw std::runtime_error("line " + std::to_string(no) + ": unknown kind '" + rest + "'");
      have_kind = true;
    } else if (key == "status") {
      if (rest != "open" && rest != "fixed")
        throw std::runtime_error("line " + std::to_string(no) + ": status must be open or fixed");
      e.status = rest;
    } else if (key == "finding") {
      e.finding = rest;
    } else if (key == "from") {
      e.from = rest;
    } else if (key == "note") {
      e.note = rest;
    } else {
      throw std::runtime_error("line " + std::to_string(no) + ": unknown key '" + key + "'");
    }
  }
  if (!have_scheme || !have_values || !have_kind)
    throw std::runtime_error("needs scheme, values and kind lines");
  if (e.scheme == Scheme::std_single && e.intervals.size() != 1)
    throw std::runtime_error("std needs one interval");
  if (e.scheme == Scheme::ctd && e.intervals.size() != 2)
    throw std::runtime_error("ctd needs two intervals");
  return e;
}

CorpusEntry read_entry(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot read");
  std::ostringstream ss;
  ss << f.rdbuf();
  try {
    return parse_entry(ss.str());
  } catch (const std::exception& ex) {
    throw std::runtime_error(path + ": " + ex.what());
  }
}

std::string entry_file_name(const CorpusEntry& e) {
  std::string key = std::string(to_string(e.scheme)) + "|" + values_line(e.cell) + "|";
  if (e.scheme != Scheme::tptd)
    for (int j : e.intervals) key += std::to_string(j) + ",";
  char hex[17];
  std::snprintf(hex, sizeof hex, "%08llx", (unsigned long long)(fnv1a(key) & 0xffffffffull));
  return std::string(to_string(e.scheme)) + "-" + hex + ".cell";
}

std::string write_entry(const std::string& dir, const CorpusEntry& e, bool* created) {
  const std::string path = (fs::path(dir) / entry_file_name(e)).string();
  if (created) *created = false;
  if (fs::exists(path)) return path;
  fs::create_directories(dir);
  io::write_file_atomically(path, to_text(e));
  if (created) *created = true;
  return path;
}

std::vector<std::string> corpus_files(const std::string& p) {
  std::vector<std::string> out;
  if (fs::is_directory(p)) {
    for (const auto& d : fs::directory_iterator(p))
      if (d.is_regular_file() && d.path().extension() == ".cell") out.push_back(d.path().string());
    std::sort(out.begin(), out.end());
  } else {
    out.push_back(p);
  }
  return out;
}

std::string replay(const CorpusEntry& e, Outcome* got) {
  Outcome o;
  switch (e.scheme) {
    case Scheme::std_single:
      o = check_std(e.cell, e.intervals.at(0));
      break;
    case Scheme::ctd:
      o = check_ctd(e.cell, e.intervals.at(0), e.intervals.at(1));
      break;
    default:
      o = check_tptd(e.cell);
      break;
  }
  if (got) *got = o;
  const std::string now(cases::to_string(o.kind));
  if (e.status == "fixed") {
    if (!o.failed()) return "";
    return "status fixed, but it fails again: " + now + " (" + o.detail + ")";
  }
  if (!o.failed())
    return "status open, but it now certifies: the failure is fixed; change \"status open\" to "
           "\"status fixed\"";
  if (o.kind != e.kind)
    return "status open, recorded kind '" + std::string(cases::to_string(e.kind)) + "', now '" +
           now + "' (" + o.detail + ")";
  if (e.scheme == Scheme::tptd && o.intervals != e.intervals) {
    std::string a, b;
    for (int j : e.intervals) a += " " + std::to_string(j);
    for (int j : o.intervals) b += " " + std::to_string(j);
    return "status open, recorded failing intervals" + a + ", now" + b;
  }
  if (e.scheme != Scheme::tptd && o.isovalues != e.isovalues)
    return "status open, the recorded intervals now have other isovalues (the levels changed)";
  return "";
}

std::string reproduce_command(const CorpusEntry& e, const std::string& path) {
  if (e.scheme == Scheme::tptd) return "tptd verify " + values_line(e.cell) + " --scheme tptd";
  return "tptd fuzz --replay " + path;
}

}  // namespace tptd::fuzz
