// The recording as JSON (everything, every key a name of the deck's vocabulary,
// shadestep/vocabulary.hpp: x4, x5, I4, I5, N4, N5, Ip, Np...) and as CSV (one row per pixel, with
// its scanline's points 4 and 5 alongside; columns NAME or NAME_COMPONENT: I4_r, Np_x, rgba8_a).
#pragma once

#include "shadestep/trace.hpp"

#include <string>

namespace shadestep::io {

std::string trace_to_json(const Recording& recording, const std::string& scene_name);
std::string trace_to_csv(const Recording& recording);

}  // namespace shadestep::io
