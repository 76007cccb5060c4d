#pragma once
#include "shadestep/atomic_file.hpp"  // moved to core (one session's forwarding header; include that instead)
