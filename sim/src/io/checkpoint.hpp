// The checkpoint file OUT.h5.ckpt of `chute run`: the resolved scene, the engine's image at a
// clock rebase, where the driver stood, and (added by the driver) the observers' accumulators.
// Contract: a checkpoint that open_checkpoint() accepts is of this scene and format, and every
// read_* either returns complete, consistent data or throws InputError naming the file.
#pragma once
#include <cstdint>
#include <string>

#include "core/engine_image.hpp"
#include "io/h5_reader.hpp"
#include "io/h5_writer.hpp"
#include "io/scene.hpp"

namespace chute {

// Where the driver stood when the checkpoint's rebase happened, i.e. in which run_until() call.
struct Progress {
  bool measuring = false;        // false: in the warm-up
  std::int64_t next_sample = 0;  // measuring: the pending sampling time (past the last: the end)
  Counters at_warmup;            // the counters at the end of the warm-up (measuring only)
  std::int64_t log_rows = 0;     // rows of the collision log so far
  double prepare_seconds = 0.0, wall_seconds = 0.0, measured_seconds = 0.0;  // wall clock so far
  double waiting_at_warmup = 0.0;  // the waiting line's time integrals (count, mass) at the end
  double waiting_mass_at_warmup = 0.0;  // of the warm-up
  std::vector<double> waiting_t;        // sampling times and the grains waiting then (measuring)
  std::vector<double> waiting_n;
};

inline std::string checkpoint_path(const std::string& output) { return output + ".ckpt"; }
// The collision log's rows since the warm-up, kept beside the checkpoint (io/collision_log.hpp).
inline std::string journal_path(const std::string& output) { return output + ".ckpt.log"; }

// The root attributes (format, scene, versions) and the engine's image.
template <int D>
void write_checkpoint_state(H5Writer& w, const Scene& s, const EngineImage<D>& im);
void write_progress(H5Writer& w, const Progress& p);

// Opens a checkpoint and checks its format and that its scene is `s` (else InputError).
H5Reader open_checkpoint(const std::string& path, const Scene& s);
template <int D>
EngineImage<D> read_image(const H5Reader& r, int n);
Progress read_progress(const H5Reader& r);

// Removes OUT.h5.ckpt and what may lie beside it (.ckpt.tmp, .ckpt.log); missing files are fine.
void remove_checkpoint(const std::string& output);

}  // namespace chute
