// SPDX-License-Identifier: MIT
// writer.vtk: particles and walls as VTK XML PolyData for ParaView, one file per
// frame and per kind, plus a .pvd collection per kind that carries the times.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "atomic_file.hpp"
#include "frame_schedule.hpp"
#include "granula/granula.hpp"
#include "output_path.hpp"
#include "vtp_format.hpp"

namespace {

using granula::writer::AtomicFile;
using granula::writer::CollectionEntry;
using granula::writer::DataArray;
using granula::writer::Encoding;
using granula::writer::PolyDataPiece;
using granula::writer::VtkType;

class WriterVtk final : public granula::Plugin {
 public:
  explicit WriterVtk(const granula::CreateArgs& args) : log_(args.log) {
    const nlohmann::json params = granula::parse_params(args);
    const auto every = granula::param<std::int64_t>(params, "every");
    walls_ = granula::param<bool>(params, "walls");
    const auto encoding = granula::param<std::string>(params, "encoding");
    subdirectory_ = granula::writer::checked_relative_path(granula::param<std::string>(params, "subdirectory"),
                                                            "subdirectory", true);
    if (every < 1) throw std::invalid_argument(fmt::format("params/every: expected an integer >= 1, got {}", every));
    schedule_ = granula::writer::FrameSchedule(every);
    if (encoding == "binary") {
      encoding_ = Encoding::kBinary;
    } else if (encoding == "ascii") {
      encoding_ = Encoding::kAscii;
    } else {
      throw std::invalid_argument(fmt::format("params/encoding: expected \"binary\" or \"ascii\", got \"{}\"", encoding));
    }
  }

  // The files this instance writes (frames and collections, each through a
  // temporary name), so the kernel can refuse a name another writer or the
  // kernel itself writes too.
  void declare(granula::Declarations& d) override {
    using granula::writer::declare_atomic_output;
    declare_atomic_output(d, subdirectory_, "particles_*.vtp", "subdirectory");
    declare_atomic_output(d, subdirectory_, "particles.pvd", "subdirectory");
    if (walls_) {
      declare_atomic_output(d, subdirectory_, "walls_*.vtp", "subdirectory");
      declare_atomic_output(d, subdirectory_, "walls.pvd", "subdirectory");
    }
  }

  void write(const granula::OutputContext& out) override {
    const std::int32_t frame = schedule_.on_write(out);
    if (frame != granula::writer::FrameSchedule::kSkip) write_frame(out, frame);
  }

  // The end state, unless it is already written (see frame_schedule.hpp).
  void finish(const granula::OutputContext& out) override {
    const std::int32_t frame = schedule_.on_finish(out);
    if (frame != granula::writer::FrameSchedule::kSkip) write_frame(out, frame);
  }

  // Checkpoints: the schedule and the frames the .pvd collections list, so a
  // continued run rewrites them with every earlier frame.
  int state_version() const override { return 1; }
  void save_state(granula::StateWriter& out) const override {
    schedule_.save(out);
    for (const auto* frames : {&particle_frames_, &wall_frames_}) {
      out.write<std::uint64_t>(frames->size());
      for (const CollectionEntry& e : *frames) out.write(e.time), out.write_string(e.file);
    }
  }
  void restore_state(granula::StateReader& in, int version) override {
    if (version != 1) throw std::runtime_error(fmt::format("state version {}, this build reads 1", version));
    schedule_.restore(in);
    for (auto* frames : {&particle_frames_, &wall_frames_}) {
      const auto n = in.read<std::uint64_t>();
      if (n > in.remaining()) throw std::runtime_error(fmt::format("{} frames in a {}-byte state", n, in.remaining()));
      frames->clear();
      for (std::uint64_t k = 0; k < n; ++k) {
        CollectionEntry e;
        e.time = in.read<double>();
        e.file = in.read_string();
        frames->push_back(std::move(e));
      }
    }
  }

 private:
  void write_frame(const granula::OutputContext& out, std::int32_t frame) {
    if (dir_.empty()) {
      dir_ = std::filesystem::path(out.output_dir ? out.output_dir : ".") / subdirectory_;
      std::filesystem::create_directories(dir_);
      log_.info("writing VTK files to {}", dir_.string());
    }
    const std::string particles = fmt::format("particles_{:06d}.vtp", frame);
    write_particles(out, dir_ / particles);
    particle_frames_.push_back({out.time, particles});
    write_collection("particles.pvd", particle_frames_);

    if (walls_ && out.n_walls > 0) {
      const std::string walls = fmt::format("walls_{:06d}.vtp", frame);
      write_walls(out, dir_ / walls);
      wall_frames_.push_back({out.time, walls});
      write_collection("walls.pvd", wall_frames_);
    }
  }

  void write_particles(const granula::OutputContext& out, const std::filesystem::path& path) {
    const granula::ParticleView& p = out.particles;
    const std::size_t n = p.size;
    if (vert_ids_.size() < n) {
      // Verts: cell k is the single point k; the same arrays serve every frame.
      const std::size_t old = vert_ids_.size();
      vert_ids_.resize(n);
      vert_offsets_.resize(n);
      for (std::size_t k = old; k < n; ++k) {
        vert_ids_[k] = static_cast<std::int64_t>(k);
        vert_offsets_[k] = static_cast<std::int64_t>(k + 1);
      }
    }
    PolyDataPiece piece;
    piece.n_points = n;
    piece.points = p.position;
    piece.verts = {n, vert_ids_.data(), n, vert_offsets_.data()};
    auto& pd = piece.point_data;
    pd.push_back({"id", VtkType::kUInt64, 1, p.id, n});
    pd.push_back({"species", VtkType::kInt32, 1, p.species, n});
    pd.push_back({"radius", VtkType::kFloat64, 1, p.radius, n});
    pd.push_back({"mass", VtkType::kFloat64, 1, p.mass, n});
    pd.push_back({"velocity", VtkType::kFloat64, 3, p.velocity, n});
    pd.push_back({"angular_velocity", VtkType::kFloat64, 3, p.angular_velocity, n});
    // Force and torque as the last step accumulated them; optional in the view.
    if (p.force) pd.push_back({"force", VtkType::kFloat64, 3, p.force, n});
    if (p.torque) pd.push_back({"torque", VtkType::kFloat64, 3, p.torque, n});
    if ((out.n_particle_scalars > 0 && !p.scalar_fields) || (out.n_particle_vec3 > 0 && !p.vec3_fields)) {
      throw std::invalid_argument("writer.vtk: the OutputContext names particle fields but holds no field arrays");
    }
    for (std::int32_t f = 0; f < out.n_particle_scalars; ++f) {
      pd.push_back({out.particle_scalar_names[f], VtkType::kFloat64, 1, p.scalar_fields[f], n});
    }
    for (std::int32_t f = 0; f < out.n_particle_vec3; ++f) {
      pd.push_back({out.particle_vec3_names[f], VtkType::kFloat64, 3, p.vec3_fields[f], n});
    }
    if (n > 0) {
      for (const DataArray& a : pd) {
        if (!a.data) throw std::invalid_argument("writer.vtk: particle array '" + a.name + "' is null");
      }
      if (!p.position) throw std::invalid_argument("writer.vtk: particle positions are null");
    }
    AtomicFile file(path);
    granula::writer::write_polydata(file, piece, encoding_);
    file.commit();
  }

  // All walls in one piece: their vertices concatenated, triangles renumbered.
  void write_walls(const granula::OutputContext& out, const std::filesystem::path& path) {
    points_.clear();
    connectivity_.clear();
    offsets_.clear();
    wall_index_.clear();
    element_index_.clear();
    for (std::int32_t w = 0; w < out.n_walls; ++w) {
      const granula::WallSurfaceView& s = out.walls[w];
      const auto base = static_cast<std::int64_t>(points_.size());
      points_.insert(points_.end(), s.vertices, s.vertices + s.n_vertices);
      for (std::int32_t t = 0; t < s.n_triangles; ++t) {
        for (int k = 0; k < 3; ++k) connectivity_.push_back(base + s.triangles[3 * t + k]);
        offsets_.push_back(static_cast<std::int64_t>(connectivity_.size()));
        wall_index_.push_back(w);
        element_index_.push_back(s.triangle_element[t]);
      }
    }
    const std::size_t n_cells = offsets_.size();
    // Wall-element fields are per element; a triangle shows its element's value.
    if (out.n_wall_scalars > 0 && !out.wall_elements.scalar_fields) {
      throw std::invalid_argument("writer.vtk: the OutputContext names wall fields but holds no field arrays");
    }
    cell_fields_.resize(static_cast<std::size_t>(out.n_wall_scalars));
    for (std::int32_t f = 0; f < out.n_wall_scalars; ++f) {
      std::vector<double>& values = cell_fields_[static_cast<std::size_t>(f)];
      values.resize(n_cells);
      const double* field = out.wall_elements.scalar_fields[f];
      for (std::size_t c = 0; c < n_cells; ++c) {
        const auto e = static_cast<std::size_t>(element_index_[c]);
        if (e >= out.wall_elements.size) {
          throw std::out_of_range(fmt::format("writer.vtk: wall triangle {} names element {} of {}", c, e,
                                              out.wall_elements.size));
        }
        values[c] = field[e];
      }
    }
    PolyDataPiece piece;
    piece.n_points = points_.size();
    piece.points = points_.data();
    piece.polys = {n_cells, connectivity_.data(), connectivity_.size(), offsets_.data()};
    piece.cell_data.push_back({"wall", VtkType::kInt32, 1, wall_index_.data(), n_cells});
    piece.cell_data.push_back({"element", VtkType::kInt32, 1, element_index_.data(), n_cells});
    for (std::int32_t f = 0; f < out.n_wall_scalars; ++f) {
      piece.cell_data.push_back({out.wall_scalar_names[f], VtkType::kFloat64, 1,
                                 cell_fields_[static_cast<std::size_t>(f)].data(), n_cells});
    }
    AtomicFile file(path);
    granula::writer::write_polydata(file, piece, encoding_);
    file.commit();
  }

  // Rewritten after every frame, so the collection is valid if the run stops.
  void write_collection(const char* name, const std::vector<CollectionEntry>& entries) {
    AtomicFile file(dir_ / name);
    granula::writer::write_collection(file, entries);
    file.commit();
  }

  granula::Log log_;
  granula::writer::FrameSchedule schedule_{1};
  bool walls_ = true;
  Encoding encoding_ = Encoding::kBinary;
  std::string subdirectory_;
  std::filesystem::path dir_;
  std::vector<CollectionEntry> particle_frames_;
  std::vector<CollectionEntry> wall_frames_;
  // Scratch kept between frames so that steady output allocates nothing.
  std::vector<std::int64_t> vert_ids_, vert_offsets_;
  std::vector<granula::Vec3> points_;
  std::vector<std::int64_t> connectivity_, offsets_;
  std::vector<std::int32_t> wall_index_, element_index_;
  std::vector<std::vector<double>> cell_fields_;
};

}  // namespace

GRANULA_PLUGIN(WriterVtk, "writer.vtk", "1.0.0", granula::kRoleWriter,
               "VTK XML PolyData (.vtp + .pvd) of particles and walls for ParaView")
