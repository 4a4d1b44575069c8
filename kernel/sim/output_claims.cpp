// SPDX-License-Identifier: MIT
// The output files plugins declared, against the kernel's and each other's.
#include "sim/output_claims.hpp"

#include <fmt/format.h>

#include "io/run_folder.hpp"
#include "sim/run.hpp"

namespace granula::kernel {

namespace {

// One position of a declaration: a character, '*' (any run without '/'), or
// the rest of a folder claim (any run, '/' included).
struct Token {
  enum Kind { kChar, kStar, kRest } kind;
  char c;
};

std::vector<Token> tokens(const std::string& claim) {
  std::vector<Token> out;
  for (char c : claim) out.push_back(c == '*' ? Token{Token::kStar, 0} : Token{Token::kChar, c});
  if (!claim.empty() && claim.back() == '/') out.push_back({Token::kRest, 0});
  return out;
}

bool wildcard(const Token& t) { return t.kind != Token::kChar; }

// A character `t` can consume: a literal one itself, '*' any but '/'.
bool accepts(const Token& t, char c) { return t.kind == Token::kRest || (t.kind == Token::kStar ? c != '/' : t.c == c); }

// Whether one path matches both token lists: a search over the pairs of
// positions (the product of the two patterns' automata). Wildcards may match
// nothing (step over them) or consume the other side's next literal character.
bool intersect(const std::vector<Token>& p, const std::vector<Token>& q) {
  const std::size_t n = p.size(), m = q.size();
  std::vector<char> seen((n + 1) * (m + 1), 0);
  std::vector<std::pair<std::size_t, std::size_t>> todo{{0, 0}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    if (seen[i * (m + 1) + j]) continue;
    seen[i * (m + 1) + j] = 1;
    if (i == n && j == m) return true;
    const auto go = [&](std::size_t a, std::size_t b) {
      if (!seen[a * (m + 1) + b]) todo.emplace_back(a, b);
    };
    if (i < n && wildcard(p[i])) go(i + 1, j);
    if (j < m && wildcard(q[j])) go(i, j + 1);
    if (i < n && j < m) {
      if (!wildcard(p[i]) && accepts(q[j], p[i].c)) go(i + 1, wildcard(q[j]) ? j : j + 1);
      if (!wildcard(q[j]) && accepts(p[i], q[j].c)) go(wildcard(p[i]) ? i : i + 1, j + 1);
    }
  }
  return false;
}

// The folders a declaration needs: "a/b/c.csv" -> "a", "a/b"; "vtk/" -> "vtk".
std::vector<std::string> folders(const std::string& claim) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < claim.size(); ++k)
    if (claim[k] == '/' && k > 0) out.push_back(claim.substr(0, k));
  return out;
}

bool is_folder(const std::string& claim) { return !claim.empty() && claim.back() == '/'; }

// `file` (not a folder claim) names a path that `other` needs as a folder.
bool file_blocks_folder(const std::string& file, const std::string& other) {
  if (is_folder(file)) return false;
  const auto f = tokens(file);
  for (const std::string& folder : folders(other))
    if (intersect(f, tokens(folder))) return true;
  return false;
}

std::string pointer_of(const LoadedConfig& config, const std::string& instance, const std::string& param) {
  const auto& pipeline = config.doc.at("pipeline");
  for (std::size_t k = 0; k < pipeline.size(); ++k)
    if (pipeline[k].value("name", std::string()) == instance)
      return param.empty() ? fmt::format("/pipeline/{}", k) : fmt::format("/pipeline/{}/params/{}", k, param);
  return "/pipeline";
}

}  // namespace

const std::vector<std::string>& kernel_output_files() {
  // run_folder's list, the checkpoints folder marked as a folder.
  static const std::vector<std::string> files = [] {
    std::vector<std::string> out;
    for (const std::string& name : kernel_output_names())
      out.push_back(name == kCheckpointFolder ? name + "/" : name);
    return out;
  }();
  return files;
}

bool output_claims_collide(const std::string& a, const std::string& b) {
  return intersect(tokens(a), tokens(b)) || file_blocks_folder(a, b) || file_blocks_folder(b, a);
}

void check_output_claims(const LoadedConfig& config, const std::vector<PluginSlot>& plugins) {
  struct Claim {
    const PluginSlot* slot;
    const OutputClaim* claim;
  };
  std::vector<Claim> earlier;
  for (const PluginSlot& slot : plugins) {
    for (const OutputClaim& c : slot.output_files) {
      const std::string at = pointer_of(config, slot.name(), c.param);
      if (c.name.empty() || c.name.front() == '/')
        throw SceneError(fmt::format("{}: {}: plugin {} declared the output file \"{}\": expected a path relative to "
                                     "the output folder",
                                     config.source_name, at, slot.name(), c.name));
      for (const std::string& kernel : kernel_output_files())
        if (output_claims_collide(c.name, kernel))
          throw SceneError(fmt::format(
              "{}: {}: plugin {} would write \"{}\" into the output folder, over the kernel's {} \"{}\"; choose "
              "another name",
              config.source_name, at, slot.name(), c.name, is_folder(kernel) ? "folder" : "file", kernel));
      for (const Claim& e : earlier)
        // A plugin's own names are its business (a frame and its temporary name).
        if (e.slot != &slot && output_claims_collide(c.name, e.claim->name))
          throw SceneError(fmt::format(
              "{}: {}: plugin {} would write \"{}\", and plugin {} (at {}) writes \"{}\": both could write the same "
              "path of the output folder; give one of them another name",
              config.source_name, at, slot.name(), c.name, e.slot->name(),
              pointer_of(config, e.slot->name(), e.claim->param), e.claim->name));
      earlier.push_back({&slot, &c});
    }
  }
}

}  // namespace granula::kernel
