// The demo project's inputs: photos of face and rib sketches of one small
// ellipsoidal orebody beside a drift, the control points the geologist would
// read off the survey pegs (one of each sketch's four read 15 mm high), and
// the script of a whole session over them.
// Used by README's demo and by the scripted-session test.
#pragma once

#include "contour/status.hpp"

#include <string>

namespace contour::tablet {

// Writes DIR/photos/*.png (all five, for --camera sim:DIR/photos), DIR/views/NAME/NAME.png
// (the camera held over one sketch), DIR/session.script (screenshots of every screen) and
// DIR/doubtful.script (for a project of its own: a network with doubtful nodes and suggested
// pins, a suggested segment tapped and flipped, its normals written before and after).
Status write_demo(const std::string& dir);

}  // namespace contour::tablet
