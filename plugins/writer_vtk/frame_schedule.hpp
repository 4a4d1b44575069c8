// SPDX-License-Identifier: MIT
#pragma once
// Which output calls a writer turns into files (shared by writer.vtk and
// writer.csv). The kernel calls write() at t = 0 and at every output time
// (frame 0, 1, 2, ...), then finish() once with the state at the end of the run
// (final = true, frame = the next number). A writer writes
//   - every k-th frame (frame % every == 0), and a write() marked final;
//   - at finish(), the end state unless it is already written (same step),
//     so a run's last state is always in the files whatever `every` says. When
//     it equals a frame skipped by `every`, it keeps that frame's number.
#include <cstdint>

#include "granula/plugin.hpp"
#include "granula/state.hpp"

namespace granula::writer {

class FrameSchedule {
 public:
  static constexpr std::int32_t kSkip = -1;

  explicit FrameSchedule(std::int64_t every) : every_(every) {}

  // The frame number to write for this write() call, or kSkip.
  std::int32_t on_write(const OutputContext& out) {
    seen_ = true;
    seen_frame_ = out.frame;
    seen_step_ = out.step;
    if (written_ && out.frame == written_frame_) return kSkip;
    if (out.frame % every_ != 0 && !out.final) return kSkip;
    return mark(out.frame, out.step);
  }

  // The frame number to write for the finish() call, or kSkip.
  std::int32_t on_finish(const OutputContext& out) {
    if (written_ && out.step == written_step_) return kSkip;
    return mark(seen_ && out.step == seen_step_ ? seen_frame_ : out.frame, out.step);
  }

  // Checkpoints (the writers' save_state / restore_state).
  void save(StateWriter& out) const {
    out.write(seen_), out.write(seen_frame_), out.write(seen_step_);
    out.write(written_), out.write(written_frame_), out.write(written_step_);
  }
  void restore(StateReader& in) {
    seen_ = in.read<bool>(), seen_frame_ = in.read<std::int32_t>(), seen_step_ = in.read<std::uint64_t>();
    written_ = in.read<bool>(), written_frame_ = in.read<std::int32_t>(), written_step_ = in.read<std::uint64_t>();
  }

 private:
  std::int32_t mark(std::int32_t frame, std::uint64_t step) {
    written_ = true;
    written_frame_ = frame;
    written_step_ = step;
    return frame;
  }

  std::int64_t every_;
  bool seen_ = false;
  std::int32_t seen_frame_ = 0;
  std::uint64_t seen_step_ = 0;
  bool written_ = false;
  std::int32_t written_frame_ = 0;
  std::uint64_t written_step_ = 0;
};

}  // namespace granula::writer
