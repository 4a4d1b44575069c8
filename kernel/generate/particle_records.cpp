// SPDX-License-Identifier: MIT
#include "generate/particle_records.hpp"

#include <algorithm>
#include <unordered_map>

namespace granula::kernel {

namespace {
std::string format_error(const std::string& source, std::size_t line, const std::string& message) {
  if (line == 0) return source + ": " + message;
  return source + ":" + std::to_string(line) + ": " + message;
}
}  // namespace

ParticleInputError::ParticleInputError(std::string source, std::size_t line, const std::string& message)
    : std::runtime_error(format_error(source, line, message)), source_(std::move(source)), line_(line) {}

void ParticleRecords::reserve(std::size_t n) {
  id.reserve(n);
  species.reserve(n);
  position.reserve(n);
  velocity.reserve(n);
  angular_velocity.reserve(n);
  radius.reserve(n);
  for (auto& values : field_values) values.reserve(n);
  for (auto& values : vec3_values) values.reserve(n);
}

std::size_t ParticleRecords::add(std::uint64_t particle_id, std::int32_t particle_species, const Vec3& x,
                                 double r, const Vec3& v, const Vec3& w) {
  id.push_back(particle_id);
  species.push_back(particle_species);
  position.push_back(x);
  velocity.push_back(v);
  angular_velocity.push_back(w);
  radius.push_back(r);
  for (auto& values : field_values) values.push_back(0.0);
  for (auto& values : vec3_values) values.push_back(Vec3{});
  return id.size() - 1;
}

std::size_t ParticleRecords::add_field(const std::string& name) {
  if (auto f = find_field(name)) return *f;
  field_names.push_back(name);
  field_values.emplace_back(size(), 0.0);
  return field_names.size() - 1;
}

std::optional<std::size_t> ParticleRecords::find_field(const std::string& name) const {
  const auto it = std::find(field_names.begin(), field_names.end(), name);
  if (it == field_names.end()) return std::nullopt;
  return static_cast<std::size_t>(it - field_names.begin());
}

std::size_t ParticleRecords::add_vec3_field(const std::string& name) {
  if (auto f = find_vec3_field(name)) return *f;
  vec3_names.push_back(name);
  vec3_values.emplace_back(size(), Vec3{});
  return vec3_names.size() - 1;
}

std::optional<std::size_t> ParticleRecords::find_vec3_field(const std::string& name) const {
  const auto it = std::find(vec3_names.begin(), vec3_names.end(), name);
  if (it == vec3_names.end()) return std::nullopt;
  return static_cast<std::size_t>(it - vec3_names.begin());
}

void ParticleRecords::append(const ParticleRecords& other) {
  // Fields first, while size() is still the old size, so new fields get 0 for
  // the particles already here.
  for (const auto& name : other.field_names) add_field(name);
  for (const auto& name : other.vec3_names) add_vec3_field(name);
  reserve(size() + other.size());
  for (std::size_t f = 0; f < field_names.size(); ++f) {
    auto& values = field_values[f];
    if (auto g = other.find_field(field_names[f])) {
      values.insert(values.end(), other.field_values[*g].begin(), other.field_values[*g].end());
    } else {
      values.resize(values.size() + other.size(), 0.0);
    }
  }
  for (std::size_t f = 0; f < vec3_names.size(); ++f) {
    auto& values = vec3_values[f];
    if (auto g = other.find_vec3_field(vec3_names[f])) {
      values.insert(values.end(), other.vec3_values[*g].begin(), other.vec3_values[*g].end());
    } else {
      values.resize(values.size() + other.size(), Vec3{});
    }
  }
  id.insert(id.end(), other.id.begin(), other.id.end());
  species.insert(species.end(), other.species.begin(), other.species.end());
  position.insert(position.end(), other.position.begin(), other.position.end());
  velocity.insert(velocity.end(), other.velocity.begin(), other.velocity.end());
  angular_velocity.insert(angular_velocity.end(), other.angular_velocity.begin(), other.angular_velocity.end());
  radius.insert(radius.end(), other.radius.begin(), other.radius.end());
}

std::uint64_t ParticleRecords::next_id() const {
  if (id.empty()) return 1;
  return *std::max_element(id.begin(), id.end()) + 1;
}

std::optional<std::size_t> ParticleRecords::find_duplicate_id() const {
  std::unordered_map<std::uint64_t, std::size_t> seen;
  seen.reserve(id.size());
  for (std::size_t p = 0; p < id.size(); ++p) {
    if (!seen.emplace(id[p], p).second) return p;
  }
  return std::nullopt;
}

bool ParticleRecords::consistent() const {
  const std::size_t n = size();
  if (species.size() != n || position.size() != n || velocity.size() != n || angular_velocity.size() != n ||
      radius.size() != n || field_values.size() != field_names.size() || vec3_values.size() != vec3_names.size()) {
    return false;
  }
  return std::all_of(field_values.begin(), field_values.end(), [n](const auto& v) { return v.size() == n; }) &&
         std::all_of(vec3_values.begin(), vec3_values.end(), [n](const auto& v) { return v.size() == n; });
}

}  // namespace granula::kernel
