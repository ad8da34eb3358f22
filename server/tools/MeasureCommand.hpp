#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace scorpion::server::tools {

// `scorpion measure --image F --calib C.yml --ref x1,y1,x2,y2,LENGTH --points
// x1,y1,x2,y2[,...] [--no-refine] [--max-tilt DEG] [--json]`: the caliper on a still picture
// offline. The reference's two points and its length (metres) set the scale at its plane;
// each four numbers of --points are a target's two points. Every point is refined to
// sub-pixel and undistorted with the calibration; each length is printed with its one-sigma
// uncertainty and what it comes from. Exit 0, 2 on bad options (naming the option), 3 when
// the picture or the calibration cannot be read. args[0] is "measure".
int measure_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace scorpion::server::tools
