// The drawings of `vision report` (report.cpp assembles the page): inline SVG for the
// timeline, semantic graphs, boards from above, the board's discovery curves and stacks of a
// game state; a state's frame as a PNG with its pieces outlined, inside an SVG that names
// them. Internal to vision.
#pragma once

#include <string>
#include <vector>

#include "onlooker/obs/states.hpp"
#include "onlooker/vision/frame.hpp"

namespace onlooker::vision::report {

/// A number with at most `digits` decimals, trailing zeros dropped.
std::string num(double v, int digits = 2);
/// The piece's mean colour as "#rrggbb" ("#999999" for a name no piece has).
std::string piece_colour(const obs::States& s, const std::string& name);

/// Frames, the quiet runs chosen as states (links to the states), the moves between them.
std::string timeline_svg(const obs::States& s);
/// One state's semantic graph: pieces stacked per place over the board, `on` arrows,
/// `contact` dashed lines.
std::string graph_svg(const obs::States& s, const obs::States::State& st);
/// The board from above with its places: one state's pieces, or (`st` null) every piece
/// position of every state.
std::string board_svg(const obs::States& s, const obs::States::State* st);
/// The board's singular values and the error curve of each axis with the chosen count.
std::string discovery_svg(const obs::States& s);
/// A game state given as stacks per place (bottom to top), `columns` places per row.
std::string stacks_svg(const obs::States& s, const std::vector<std::vector<std::string>>& places,
                       size_t columns);

/// A state's frame as a picture: the PNG (scaled down by a whole factor to at most
/// `max_width` pixels wide) with each piece's pixels outlined, in an SVG that boxes and
/// labels every piece with its name and attributes.
struct Picture {
  std::string svg;
  size_t outlined = 0;               // pieces found in the frame
  std::vector<std::string> missing;  // pieces of the state not found in it
};
Picture state_picture(const obs::States& s, const obs::States::State& st, const Frame& frame,
                      uint32_t max_width);

}  // namespace onlooker::vision::report
