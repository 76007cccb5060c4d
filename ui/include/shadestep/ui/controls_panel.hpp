// The transport bar (play, pause, speed, step one pixel / scanline / polygon, the timeline) and
// the scene controls that re-render live (light, material, viewer, flat point, mesh, normals).
#pragma once

#include "shadestep/ui/app_state.hpp"
#include "shadestep/ui/session.hpp"

namespace shadestep::ui {

// Returns true when the step or playback changed.
bool TransportBar(const Recording* recording, const RenderStatus& status, AppState* state);
// Returns true when a control changed (the caller passes the new controls to the session).
bool SceneControlsPanel(SceneControls* controls, const Snapshot& snapshot, Language lang);

}  // namespace shadestep::ui
