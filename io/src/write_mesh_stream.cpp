// TetFileStream / TriFileStream: a sectioned format (mesh_layouts.h) written piece by piece.
// In place (where region_file.h can): the aligned sections go to their regions of the file being
// made, the others but the numbers-only ones to spool files (spool_file.h); at commit a padded
// file is finished in place (texts into the gaps, the gaps closed), each byte of the big
// sections written once. Otherwise (other file systems, WriteOptions::in_place false, or an
// unpadded small mesh) commit() writes text 0, section 0, text 1, ... into an AtomicFile, copying
// each section from where it was kept, so the disk holds about one output size plus the largest
// section at the peak.
#include "tptd/io/write_mesh_stream.h"

#include "mesh_checks.h"
#include "mesh_layouts.h"
#include "mesh_out.h"
#include "region_file.h"
#include "spool_file.h"

namespace tptd::io {

namespace detail {

namespace {

const std::vector<std::array<std::uint32_t, 4>>& cells_of(const TetMesh& m) {
  return m.tets;
}
const std::vector<std::array<std::uint32_t, 3>>& cells_of(const TriMesh& m) {
  return m.triangles;
}
// Whether a piece has case codes (none for surfaces), and a check that they fit its tets.
bool has_cases(const std::string& path, const TetMesh& m) {
  check_cases(path, m);
  return !m.tet_case.empty();
}
bool has_cases(const std::string&, const TriMesh&) {
  return false;
}

// A per-array choice (values or cases present) that every non-empty piece must make alike.
class Presence {
 public:
  void see(const std::string& path, std::uint64_t items, bool present, const char* what) {
    if (items == 0) return;
    if (known_ && present != present_)
      throw OutputError(path + ": a piece " + (present ? "has " : "has no ") + what +
                        " unlike the pieces before it");
    known_ = true;
    present_ = present;
  }
  bool present() const { return known_ && present_; }

 private:
  bool known_ = false, present_ = false;
};

}  // namespace

template <typename Mesh>
class SectionStream {
 public:
  SectionStream(const std::string& path, const Layout<Mesh>& layout, const WriteOptions& o)
      : path_(path), layout_(layout), options_(o) {
    if (o.compress) throw OutputError(path + ": compression is only available for .vtu output");
    check_output_writable(path);
    std::size_t regions = 0;
    for (const Section<Mesh>& s : layout_.sections)
      region_of_.push_back(s.aligned ? regions++ : kNoRegion);
    if (o.in_place) region_file_ = RegionFile::open(path, regions);
    for (std::size_t i = 0; i < layout_.sections.size(); ++i) {
      const bool kept = layout_.sections[i].numbers_only || (region_file_ && in_region(i));
      spools_.push_back(kept ? nullptr : std::make_unique<SpoolFile>(path));
    }
  }

  void add(const Mesh& piece, std::uint64_t first_vertex) {
    if (state_ != State::open)
      throw OutputError(path_ + (state_ == State::committed ? ": piece added after commit"
                                                            : ": piece added after a failure"));
    if (first_vertex != totals_.points)
      throw OutputError(path_ + ": a piece starts at vertex " + u(first_vertex) + ", not at " +
                        u(totals_.points) + " (the points so far)");
    check_values_and_size(path_, piece, first_vertex);
    const bool cases = has_cases(path_, piece);
    check_indices(path_, cells_of(piece), first_vertex + piece.points.size(), totals_.cells);
    values_.see(path_, piece.points.size(), !piece.point_values.empty(), "point values");
    cases_.see(path_, cells_of(piece).size(), cases, "case codes");

    state_ = State::failed;  // until the piece is written whole
    const PieceAt<Mesh> at{piece, first_vertex, totals_.cells};
    for (std::size_t i = 0; i < layout_.sections.size(); ++i) {
      const Section<Mesh>& section = layout_.sections[i];
      if (section.numbers_only) continue;
      SpoolFile* spool = spools_[i].get();
      encode_in_blocks(
          item_count(section.items, piece), kBlockItems, thread_count(options_),
          [&](std::uint64_t f, std::uint64_t l, std::string& s) { section.encode(at, f, l, s); },
          [&](const std::string& block) {
            if (spool)
              spool->append(block);
            else
              region_file_->append(region_of_[i], block);
          });
    }
    if (layout_.needs_bounds) totals_.add_bounds(piece.points);
    totals_.points += piece.points.size();
    totals_.cells += cells_of(piece).size();
    totals_.values = values_.present();
    totals_.cases = cases_.present();
    state_ = State::open;
  }

  bool in_place() const { return region_file_ != nullptr || placed_; }

  void commit() {
    if (state_ != State::open)
      throw OutputError(
          path_ + (state_ == State::committed ? ": committed twice" : ": commit after a failure"));
    state_ = State::failed;
    placed_ = region_file_ != nullptr;
    if (region_file_ && padded(totals_))
      commit_in_place();
    else
      commit_by_copy();
    state_ = State::committed;
  }

 private:
  static constexpr std::size_t kNoRegion = ~std::size_t{0};
  bool in_region(std::size_t i) const { return region_of_[i] != kNoRegion; }

  // Section i's bytes at out.offset(), from wherever they were kept (or made from the totals).
  void copy_section(std::size_t i, Out& out) {
    const Section<Mesh>& section = layout_.sections[i];
    if (spools_[i]) {
      out.spool(*spools_[i]);
      spools_[i].reset();
    } else if (section.numbers_only) {
      static const Mesh kNone{};
      const PieceAt<Mesh> none{kNone, 0, 0};
      write_blocks(
          out, item_count(section.items, totals_), options_,
          [&](std::uint64_t f, std::uint64_t l, std::string& s) { section.encode(none, f, l, s); });
    } else {
      region_file_->read(region_of_[i],
                         [&](const char* data, std::size_t size) { out.bytes(data, size); });
    }
  }

  void commit_by_copy() {
    Out out(path_, options_);
    write_in_order(out, layout_, totals_, [&](std::size_t i, Out& o) { copy_section(i, o); });
    out.commit();
    region_file_.reset();
  }

  std::uint64_t section_bytes(std::size_t i) const {
    const Section<Mesh>& section = layout_.sections[i];
    if (item_count(section.items, totals_) == 0) return 0;
    if (spools_[i]) return spools_[i]->size();
    if (section.numbers_only) return section.bytes(totals_);
    return region_file_->size(region_of_[i]);
  }

  void commit_in_place() {
    RegionFile& file = *region_file_;
    file.flush();
    const auto bytes = [&](std::size_t s) { return section_bytes(s); };
    const auto in_place = [&](std::size_t i) { return aligned_in_file(layout_, totals_, i); };
    // Room for each gap's texts (each hole inserted moves the regions after it).
    std::uint64_t from = 0;
    for (std::size_t i = 0; i < layout_.sections.size(); ++i)
      if (in_place(i)) {
        file.reserve_before(region_of_[i], from, gap_bound(layout_, totals_, i, bytes));
        from = file.start(region_of_[i]) + file.size(region_of_[i]);
      }
    Out out(file, 0);
    write_in_order(out, layout_, totals_, [&](std::size_t i, Out& o) {
      if (!in_place(i)) return copy_section(i, o);
      const std::size_t r = region_of_[i];
      o.flush_and_move_to(o.offset());
      file.close_up_to(r, o.offset());
      o.flush_and_move_to(file.start(r) + file.size(r));
    });
    out.flush_and_move_to(out.offset());
    file.publish(out.offset(), options_.fsync);
    region_file_.reset();
  }

  enum class State { open, failed, committed };
  std::string path_;
  const Layout<Mesh>& layout_;
  WriteOptions options_;
  std::vector<std::size_t> region_of_;       // a section's region in region_file_, or kNoRegion
  std::unique_ptr<RegionFile> region_file_;  // null: every section is spooled
  std::vector<std::unique_ptr<SpoolFile>> spools_;  // null: numbers-only or in a region
  MeshTotals totals_;
  Presence values_, cases_;
  State state_ = State::open;
  bool placed_ = false;  // region_file_ was there until commit
};

}  // namespace detail

namespace {

const detail::Layout<TetMesh>& streamable(const std::string& path, TetFormat format) {
  if (format == TetFormat::vtu)
    throw OutputError(path +
                      ": .vtu cannot be written piece by piece (its header holds the arrays' "
                      "sizes); write partitioned VTK (.pvtu) instead");
  return detail::tet_layout(format);
}

}  // namespace

TetFileStream::TetFileStream(const std::string& path, TetFormat format, const WriteOptions& options)
    : impl_(std::make_unique<detail::SectionStream<TetMesh>>(path, streamable(path, format),
                                                             options)) {}
TetFileStream::~TetFileStream() = default;
void TetFileStream::add(const TetMesh& piece, std::uint64_t first_vertex) {
  impl_->add(piece, first_vertex);
}
void TetFileStream::commit() {
  impl_->commit();
}
bool TetFileStream::in_place() const {
  return impl_->in_place();
}

TriFileStream::TriFileStream(const std::string& path, SurfaceFormat format,
                             const WriteOptions& options)
    : impl_(std::make_unique<detail::SectionStream<TriMesh>>(path, detail::tri_layout(format),
                                                             options)) {}
TriFileStream::~TriFileStream() = default;
void TriFileStream::add(const TriMesh& piece, std::uint64_t first_vertex) {
  impl_->add(piece, first_vertex);
}
void TriFileStream::commit() {
  impl_->commit();
}
bool TriFileStream::in_place() const {
  return impl_->in_place();
}

}  // namespace tptd::io
