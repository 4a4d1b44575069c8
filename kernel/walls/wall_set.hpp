// SPDX-License-Identifier: MIT
#pragma once
// All walls of a run: geometry, prescribed motion, per-element fields, the
// particle-wall candidate list with its contact history, contact detection and
// the tessellated surfaces for writers.
//
// Elements. Each analytic wall (plane, disc, cylinder) is one element; each
// triangle of a mesh wall is one element. Global element ids run over the walls
// in the order they were added, contiguous per wall.
//
// Per step, in this order:
//   set_time(t)                       every wall to its exact pose at t
//   update_candidates(x, r, n, ...)   rebuilds the candidate list if needed
//   find_contacts(x, v, w, r, n, ...) contacts within range, into a WallContacts
// and remap_particles(old_to_new, n) whenever the store re-sorts, inserts or
// deletes particles (the next update_candidates then rebuilds, keeping history).
//
// Candidates. Per particle (CSR: candidate_offsets, candidate_elements,
// ascending element ids per particle) the elements with gap < range + skin at
// the last build. Each entry is a slot of history(). The list is rebuilt when
// forced, after remap_particles, when the particle count or the skin changed,
// or when  max particle displacement (+ radius growth) + max wall surface
// displacement + range growth  since the last build exceeds skin / 2. Motions
// that leave a surface invariant contribute nothing: a plane rotating about its
// normal or translating within itself, a disc or cylinder rotating about its
// own axis. A plane rotating about any other axis forces a rebuild every step.
//
// History. Plugins add fields through history().add_field() before the first
// build. A rebuild carries each (particle, element) pair's history to its new
// slot. A contact that was in range at the previous find_contacts and is not
// any more is listed in ended_contacts() with its history intact, and its slot
// is zeroed at the start of the next update_candidates rebuild or
// find_contacts, so a contact that ended restarts with zero history (and the
// kernel can read, e.g., a contact record of the ended contact in between).
// The slot's active() flag is cleared at once. When a particle's single
// contact with a mesh moves from one triangle to a neighbour (rolling across an
// edge), its history moves along, so a flat mesh behaves like a plane.
//
// Mesh contacts. One contact per local minimum of the distance over the mesh
// surface: face contacts are kept; an edge or vertex contact is kept only if
// every triangle sharing that edge or vertex has the same closest point (so a
// sphere on a flat mesh near an edge or vertex gets one contact, while a convex
// edge of a box gets its contact); contacts of one wall with the same closest
// point are merged (the one whose slot was active is kept, else the lowest
// element). On boundary edges and vertices (and on meshes whose vertices are
// not shared, where every edge is a boundary) an edge or vertex contact is also
// dropped when the particle has a face contact with the same wall. A held
// contact (Declarations::hold_wall_contacts: a liquid bridge) is never dropped
// by these rules, only by its gap passing the held range: a bridge to one
// triangle survives the particle rolling across a concave edge onto another.
//
// Threads. OpenMP over particles, contiguous blocks, per-thread buffers
// concatenated in thread order: contacts come out in particle order, the same
// for any thread count.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/history_store.hpp"
#include "granula/vec3.hpp"
#include "granula/views.hpp"
#include "walls/rigid_motion.hpp"
#include "walls/stl_reader.hpp"
#include "walls/triangle_mesh.hpp"
#include "walls/wall_contacts.hpp"
#include "walls/wall_geometry.hpp"

namespace granula::kernel {

enum class WallKind { kPlane, kDisc, kCylinder, kMesh };
enum class CylinderSide { kInside, kOutside };
const char* wall_kind_name(WallKind kind);  // "plane", "disc", "cylinder", "mesh"

// A contact that left interaction range at the last find_contacts.
struct EndedWallContact {
  std::int32_t particle = 0;
  std::int32_t element = 0;
  std::int32_t slot = 0;  // history still readable until the next find_contacts or rebuild
};

struct CandidateStats {
  std::size_t builds = 0;           // all builds, the first included
  std::size_t forced = 0;           // by the caller, remap_particles or a changed count/skin
  std::size_t by_displacement = 0;  // by the skin criterion (particles, walls or range)
  std::size_t entries = 0;          // candidate entries after the last build
};

struct StateAccess;  // checkpoints: sim/simulation_state.cpp saves and restores every member that lasts between steps

class WallSet {
  friend struct StateAccess;

 public:
  WallSet();
  ~WallSet();
  WallSet(const WallSet&) = delete;
  WallSet& operator=(const WallSet&) = delete;

  // ---- Building. Vectors need not be unit length; each returns the wall index.
  // Invalid geometry (zero normal, radius <= 0, ...) throws std::invalid_argument
  // naming the wall.
  int add_plane(const std::string& name, const Vec3& point, const Vec3& normal, int material,
                const RigidMotion& motion = {});
  int add_disc(const std::string& name, const Vec3& center, const Vec3& normal, double radius, int material,
               const RigidMotion& motion = {});
  int add_cylinder(const std::string& name, const Vec3& base, const Vec3& axis, double radius, double length,
                   CylinderSide side, int material, const RigidMotion& motion = {});
  int add_mesh(const std::string& name, const std::vector<Triangle>& triangles, int material,
               const RigidMotion& motion = {});

  std::size_t wall_count() const { return walls_.size(); }
  const std::string& name(int wall) const;
  WallKind kind(int wall) const;
  const RigidMotion& motion(int wall) const;
  std::int32_t first_element(int wall) const;
  std::int32_t element_count(int wall) const;
  std::size_t element_count() const { return element_wall_.size(); }
  std::int32_t element_wall(std::int32_t element) const { return element_wall_[static_cast<std::size_t>(element)]; }
  const TriangleMesh* mesh(int wall) const;  // nullptr for analytic walls

  // ---- Motion.
  void set_time(double t);
  double time() const { return time_; }
  const Pose& pose(int wall) const;
  Vec3 angular_velocity(int wall) const;
  Vec3 surface_velocity(int wall, const Vec3& p) const;  // at lab point p, current time
  // Closest point of one element to centre x at the current time (lab frame),
  // without mesh de-duplication. feature: the triangle feature (kFace otherwise).
  WallPoint closest_point(std::int32_t element, const Vec3& x, TriangleFeature* feature = nullptr) const;
  // Upper bound on the displacement of any surface point of `wall` between t0 and
  // t1 (0 for invariant motions, infinity for a plane tilting about another axis).
  double surface_displacement(int wall, double t0, double t1) const;

  // ---- Per-element scalar fields (e.g. liquid volume per triangle). Adding an
  // existing name returns its index.
  int add_scalar_field(const std::string& name, double initial);
  int find_scalar_field(const std::string& name) const;  // -1 if absent
  const std::vector<std::string>& scalar_field_names() const { return field_names_; }
  double* scalar_field(int field) { return fields_[static_cast<std::size_t>(field)].data(); }
  WallElementView element_view();  // valid until the next add_* or add_scalar_field

  // ---- Contact detection.
  // Threads the detection loops may use (each uses fewer when it has little work).
  void set_threads(int threads) { threads_ = threads < 1 ? 1 : threads; }
  HistoryStore& history() { return history_; }
  // Contacts whose first value of one of these history fields is non-zero are
  // found up to `held_range` instead of `range` (Declarations::hold_wall_contacts).
  void set_hold_fields(std::vector<PairHistoryId> fields) { hold_fields_ = std::move(fields); }
  // Returns true if the list was rebuilt.
  bool update_candidates(const Vec3* x, const double* r, std::size_t n, double range, double skin, bool force);
  // old_to_new[i]: new index of old particle i, or -1 if it was deleted; new
  // particles are those no old index maps to.
  void remap_particles(const std::vector<std::int32_t>& old_to_new, std::size_t new_count);
  // Throws std::logic_error if n differs from the count of the last build.
  void find_contacts(const Vec3* x, const Vec3* v, const Vec3* w, const double* r, std::size_t n, double range,
                     WallContacts& out, double held_range = 0.0);
  // ---- Queries for spheres the kernel does not store (droplets, insertions):
  // for each sphere, the element it touches (gap = distance - r <= 0) with the
  // smallest gap, ties to the lowest element, or -1. Serial; at the current time.
  void touching_elements(const Vec3* x, const double* r, std::size_t n, std::int32_t* element) const;

  // The contacts that ended at the last find_contacts, in particle order.
  const std::vector<EndedWallContact>& ended_contacts() const { return ended_; }
  const std::vector<std::int32_t>& candidate_offsets() const { return offsets_; }
  const std::vector<std::int32_t>& candidate_elements() const { return elements_; }
  std::size_t rebuild_count() const { return stats_.builds; }
  const CandidateStats& candidate_stats() const { return stats_; }

  // ---- Output. Every wall's current surface, triangulated in lab coordinates:
  // meshes as they are, a disc as a 64-segment fan, a cylinder as 64 quads, a
  // plane as a square of half-size plane_half_size (<= 0: half the box
  // diagonal) around the box centre's projection, clipped to the box. Views stay
  // valid until the next call.
  const std::vector<WallSurfaceView>& surfaces(const Vec3& box_min, const Vec3& box_max,
                                               double plane_half_size = 0.0);
  static constexpr int kDisplaySegments = 64;

 private:
  struct Wall;
  struct ThreadScratch;

  int add_wall(std::unique_ptr<Wall> wall);
  const Wall& wall(int index) const;
  void update_lab_geometry(Wall& w) const;
  double max_particle_displacement(const Vec3* x, const double* r, std::size_t n) const;
  double max_wall_displacement() const;
  void build(const Vec3* x, const double* r, std::size_t n, double range, double skin);
  void collect_candidates(const Vec3& x, double r, double cutoff, ThreadScratch& scratch) const;
  void remap_history(std::size_t n);
  // The gap below which a slot's contact counts: its range, or the held range.
  struct Reach {
    double range = 0.0, held = 0.0;
    const HistoryStore* history = nullptr;
    const std::vector<PairHistoryId>* holds = nullptr;
    double of(std::int32_t slot, bool active) const;
  };
  void contacts_of_particle(std::size_t i, const Vec3& x, const Vec3& v, const Vec3& w, double r, const Reach& reach,
                            ThreadScratch& scratch);
  void mesh_group(std::size_t i, const Wall& wall, std::size_t begin, std::size_t end, const Vec3& x,
                  const Vec3& v, const Vec3& w, double r, const Reach& reach, ThreadScratch& scratch);
  void emit(ThreadScratch& scratch, std::size_t i, std::int32_t element, std::int32_t slot, const Wall& wall,
            const Vec3& point, const Vec3& normal, double gap, const Vec3& v, const Vec3& w, double r);
  void move_history(std::int32_t from, std::int32_t to);
  void flush_ended();
  void ensure_scratch(int threads);

  std::vector<std::unique_ptr<Wall>> walls_;
  std::vector<std::int32_t> element_wall_, element_material_;
  std::vector<double> element_area_;
  std::vector<std::string> field_names_;
  std::vector<std::vector<double>> fields_;
  std::vector<double> field_initial_;
  std::vector<double*> field_pointers_;
  double time_ = 0.0;
  int threads_ = 1;

  HistoryStore history_;
  std::vector<PairHistoryId> hold_fields_;
  std::vector<std::int32_t> offsets_{0}, elements_;
  std::vector<std::int32_t> rows_;  // particles with at least one candidate
  std::vector<EndedWallContact> ended_;
  std::vector<std::int32_t> new_offsets_, new_elements_, new_to_old_;
  std::vector<Vec3> ref_x_;
  std::vector<double> ref_r_;
  double ref_time_ = 0.0;
  double built_range_ = 0.0, built_skin_ = -1.0;
  bool built_ = false, force_rebuild_ = false;
  std::vector<std::int32_t> pending_old_of_new_;  // from remap_particles, until the next build
  bool remap_pending_ = false;
  CandidateStats stats_;
  std::vector<std::unique_ptr<ThreadScratch>> scratch_;
  mutable std::unique_ptr<ThreadScratch> query_scratch_;  // touching_elements (serial)

  std::vector<std::vector<Vec3>> surface_vertices_;
  std::vector<std::vector<std::int32_t>> surface_triangles_, surface_elements_;
  std::vector<WallSurfaceView> surfaces_;
};

// Relative tolerance (times the particle radius) under which two closest points
// on a mesh are the same point.
inline constexpr double kSamePointTolerance = 1e-8;

}  // namespace granula::kernel
