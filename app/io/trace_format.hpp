// The recording as JSON (everything, every key a name of the deck's vocabulary,
// shadestep/vocabulary.hpp: x4, x5, I4, I5, N4, N5, Ip, Np...) and as CSV (one row per pixel, with
// its scanline's points 4 and 5 alongside; columns NAME or NAME_COMPONENT: I4_r, Np_x, rgba8_a),
// and a pixel's history as JSON.
#pragma once

#include "shadestep/pixel_history.hpp"
#include "shadestep/trace.hpp"

#include <string>

namespace shadestep::io {

std::string trace_to_json(const Recording& recording, const std::string& scene_name);
std::string trace_to_csv(const Recording& recording);
// A pixel's history (shadestep/pixel_history.hpp): every polygon whose box covers the pixel, in
// drawing order, with its outcome, its fragment's depths, the edge that left the centre out and
// the owner of that centre by the top-left rule (an index into "history").
std::string history_to_json(const PixelHistory& history, const std::string& scene_name);

}  // namespace shadestep::io
