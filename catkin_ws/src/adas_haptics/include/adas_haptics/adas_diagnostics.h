// The ADAS transform's health on /diagnostics (diagnostic_updater): written from its last output
// by a pure function (tested without a roscore).
#pragma once

#include <diagnostic_updater/DiagnosticStatusWrapper.h>

#include "adas_haptics/adas_core.h"

namespace adas_haptics {

/// ERROR while a safety stop is in force (its reason and detail), WARN while the vehicle stands
/// waiting for the driver (no direction yet, pedal release) or the safety envelope recovers,
/// OK otherwise; the values: direction, g_m, g_s, v_s, the envelope's state, the slip estimate.
/// `assist`: the ADAS's mode.
void fillStatus(const AdasOutput& o, bool assist, diagnostic_updater::DiagnosticStatusWrapper& st);

}  // namespace adas_haptics
