#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace scorpion::server::tools {

// `scorpion stitch --dir DIR --out PANO.jpg [--calib C.yml] [--width N] [--json]`: stitches the
// PNG/JPEG photos of DIR (in name order, the order of a sweep; any overlapping photos of one
// camera turning about its centre, real ones included) into an equirectangular 2:1 JPEG with
// the photosphere pipeline, and prints what became of each photo (heading, elevation, gain),
// the focal length, the residual and whether the loop closed. --calib gives the camera (OpenCV
// YAML from `scorpion calibrate`), else the focal length comes from the photos. Exit 0 on a
// picture, 3 when the photos cannot be stitched, 2 on bad options. args[0] is "stitch".
int stitch_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace scorpion::server::tools
