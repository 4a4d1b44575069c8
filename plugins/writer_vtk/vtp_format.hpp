// SPDX-License-Identifier: MIT
#pragma once
// Encoders for the two VTK XML files writer.vtk produces: a PolyData piece
// (.vtp) and a time collection (.pvd). Format: "VTK File Formats", VTK User's
// Guide 11th ed. (Kitware 2010), ch. 19, and the VTK XML reader sources
// (vtkXMLDataParser): in appended raw encoding every array is one block
//   [byte count as header_type][raw little/big-endian values]
// and a DataArray's `offset` counts bytes from the first byte after the '_'
// that opens the appended section.
#include <bit>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "atomic_file.hpp"
#include "granula/vec3.hpp"

namespace granula::writer {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are written as raw 3N doubles");

enum class Encoding { kBinary, kAscii };
enum class VtkType { kInt32, kInt64, kUInt64, kFloat64 };

inline const char* vtk_type_name(VtkType t) {
  switch (t) {
    case VtkType::kInt32: return "Int32";
    case VtkType::kInt64: return "Int64";
    case VtkType::kUInt64: return "UInt64";
    case VtkType::kFloat64: return "Float64";
  }
  return "?";
}

inline std::size_t vtk_type_size(VtkType t) { return t == VtkType::kInt32 ? 4 : 8; }

// One array to write; it points into the caller's memory, nothing is copied.
struct DataArray {
  std::string name;
  VtkType type = VtkType::kFloat64;
  int components = 1;
  const void* data = nullptr;
  std::size_t tuples = 0;
  std::size_t bytes() const { return tuples * static_cast<std::size_t>(components) * vtk_type_size(type); }
};

// Cells of one kind (Verts or Polys) as VTK stores them: the concatenated point
// ids of all cells and, per cell, the end offset of its ids in `connectivity`.
struct CellBlock {
  std::size_t count = 0;
  const std::int64_t* connectivity = nullptr;
  std::size_t connectivity_size = 0;
  const std::int64_t* offsets = nullptr;  // count entries
};

struct PolyDataPiece {
  std::size_t n_points = 0;
  const Vec3* points = nullptr;
  std::vector<DataArray> point_data;
  std::vector<DataArray> cell_data;
  CellBlock verts;
  CellBlock polys;
};

// The byte order this machine writes raw blocks in.
inline const char* vtk_byte_order() {
  return std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
}

inline std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace detail {

// Appends an array's values as text, one tuple per line; doubles exactly as
// printf's %.17g (std::to_chars: same bytes, several times faster), so ascii
// and binary files hold the same numbers.
inline void append_ascii(fmt::memory_buffer& buf, const DataArray& a) {
  const std::size_t n = a.tuples * static_cast<std::size_t>(a.components);
  char text[40];
  for (std::size_t k = 0; k < n; ++k) {
    std::to_chars_result r{};
    switch (a.type) {
      case VtkType::kInt32: r = std::to_chars(text, text + 39, static_cast<const std::int32_t*>(a.data)[k]); break;
      case VtkType::kInt64: r = std::to_chars(text, text + 39, static_cast<const std::int64_t*>(a.data)[k]); break;
      case VtkType::kUInt64: r = std::to_chars(text, text + 39, static_cast<const std::uint64_t*>(a.data)[k]); break;
      case VtkType::kFloat64:
        r = std::to_chars(text, text + 39, static_cast<const double*>(a.data)[k], std::chars_format::general, 17);
        break;
    }
    *r.ptr++ = (k + 1) % static_cast<std::size_t>(a.components) == 0 ? '\n' : ' ';
    buf.append(text, r.ptr);
  }
}

class PieceEmitter {
 public:
  PieceEmitter(AtomicFile& file, Encoding encoding) : file_(file), encoding_(encoding) {}

  // Writes the DataArray element: inline values (ascii) or a reference into
  // the appended block, remembered for append_blocks().
  void array(const DataArray& a, const char* indent) {
    auto it = std::back_inserter(xml_);
    fmt::format_to(it, "{}<DataArray type=\"{}\" Name=\"{}\"", indent, vtk_type_name(a.type), xml_escape(a.name));
    if (a.components != 1) fmt::format_to(it, " NumberOfComponents=\"{}\"", a.components);
    if (encoding_ == Encoding::kBinary) {
      fmt::format_to(it, " format=\"appended\" offset=\"{}\"/>\n", offset_);
      offset_ += sizeof(std::uint64_t) + a.bytes();
      blocks_.push_back(a);
      return;
    }
    fmt::format_to(it, " format=\"ascii\">\n");
    append_ascii(xml_, a);
    fmt::format_to(it, "{}</DataArray>\n", indent);
    if (xml_.size() > (std::size_t{1} << 20)) flush();
  }

  void text(std::string_view s) { xml_.append(s.data(), s.data() + s.size()); }
  template <class... Args>
  void format(fmt::format_string<Args...> f, Args&&... args) {
    fmt::format_to(std::back_inserter(xml_), f, std::forward<Args>(args)...);
  }

  void flush() {
    file_.write(xml_.data(), xml_.size());
    xml_.clear();
  }

  // Binary path: the raw blocks go straight from the caller's arrays to the
  // file, one fwrite each, no per-value work.
  void append_blocks() {
    if (encoding_ != Encoding::kBinary) return;
    text("  <AppendedData encoding=\"raw\">\n   _");
    flush();
    for (const DataArray& a : blocks_) {
      const std::uint64_t bytes = a.bytes();
      file_.write(&bytes, sizeof bytes);
      file_.write(a.data, a.bytes());
    }
    text("\n  </AppendedData>\n");
  }

 private:
  AtomicFile& file_;
  Encoding encoding_;
  fmt::memory_buffer xml_;
  std::uint64_t offset_ = 0;
  std::vector<DataArray> blocks_;
};

inline void emit_cells(PieceEmitter& e, const char* element, const CellBlock& cells) {
  e.format("      <{}>\n", element);
  e.array({"connectivity", VtkType::kInt64, 1, cells.connectivity, cells.connectivity_size}, "        ");
  e.array({"offsets", VtkType::kInt64, 1, cells.offsets, cells.count}, "        ");
  e.format("      </{}>\n", element);
}

}  // namespace detail

// Writes one complete .vtp file (a single Piece) into `file`.
inline void write_polydata(AtomicFile& file, const PolyDataPiece& piece, Encoding encoding) {
  detail::PieceEmitter e(file, encoding);
  e.format("<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"{}\" header_type=\"UInt64\">\n"
           "  <PolyData>\n"
           "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" NumberOfStrips=\"0\""
           " NumberOfPolys=\"{}\">\n",
           vtk_byte_order(), piece.n_points, piece.verts.count, piece.polys.count);
  if (!piece.point_data.empty()) {
    e.text("      <PointData>\n");
    for (const DataArray& a : piece.point_data) e.array(a, "        ");
    e.text("      </PointData>\n");
  }
  if (!piece.cell_data.empty()) {
    e.text("      <CellData>\n");
    for (const DataArray& a : piece.cell_data) e.array(a, "        ");
    e.text("      </CellData>\n");
  }
  e.text("      <Points>\n");
  e.array({"Points", VtkType::kFloat64, 3, piece.points, piece.n_points}, "        ");
  e.text("      </Points>\n");
  if (piece.verts.count > 0) detail::emit_cells(e, "Verts", piece.verts);
  if (piece.polys.count > 0) detail::emit_cells(e, "Polys", piece.polys);
  e.text("    </Piece>\n  </PolyData>\n");
  e.append_blocks();
  e.text("</VTKFile>\n");
  e.flush();
}

// One entry of a .pvd collection: a file (relative to the .pvd) at a time.
struct CollectionEntry {
  double time = 0.0;
  std::string file;
};

inline void write_collection(AtomicFile& file, const std::vector<CollectionEntry>& entries) {
  fmt::memory_buffer buf;
  auto it = std::back_inserter(buf);
  fmt::format_to(it,
                 "<?xml version=\"1.0\"?>\n"
                 "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"{}\">\n"
                 "  <Collection>\n",
                 vtk_byte_order());
  for (const CollectionEntry& entry : entries) {
    fmt::format_to(it, "    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", entry.time,
                   xml_escape(entry.file));
  }
  fmt::format_to(it, "  </Collection>\n</VTKFile>\n");
  file.write(buf.data(), buf.size());
}

}  // namespace granula::writer
