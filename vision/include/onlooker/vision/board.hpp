// Board discovery (thesis §3.2): the board frame from the plane normal and the SVD of the
// pieces' positions over the game states, the game's dimensionality from the singular
// values, and the places as 1-D k-means clusters per board axis with k chosen by the elbow
// of the error curve or by the silhouette.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "onlooker/vision/frame.hpp"

namespace onlooker::vision {

/// Exact 1-D k-means (dynamic programming over sorted values): sorted cluster centres and,
/// per input value, its cluster index. `sse` receives the within-cluster squared error.
std::vector<double> kmeans_1d(const std::vector<double>& values, int k,
                              std::vector<int>* labels = nullptr, double* sse = nullptr);

struct KChoice {
  int k = 1;
  std::vector<double> sse;         // sse[k-1] for k = 1..k_max
  std::vector<double> silhouette;  // silhouette[k-1] (0 for k = 1)
};

/// Chooses the number of clusters of 1-D data. "elbow": the k after the largest relative
/// drop of the error, if that drop is at least `min_drop` times (else 1), with errors
/// floored at `noise`² per point. "silhouette": the k in 2..k_max with the best mean
/// silhouette, or 1 when none exceeds 0.5.
/// Places closer than `min_gap` cannot both hold a piece: k is lowered until adjacent
/// centres are at least that far apart (0: no limit).
KChoice choose_k(const std::vector<double>& values, int k_max, const std::string& method,
                 double min_drop = 4.0, double noise = 0.003, double min_gap = 0.0);

struct BoardParams {
  double dimension_ratio = 0.25;   // 2-D when the second singular value is this large
  int k_max = 12;                  // largest number of places tried per axis
  std::string k_method = "elbow";  // or "silhouette"
  double elbow_min_drop = 4.0;
  double noise = 0.003;            // position noise floor, metres
  double min_place_gap = 0.0;      // places are at least this far apart, metres (extract sets
                                   // it from the pieces' widths unless given)
  // How a 2-D grid's rotation is chosen: false, the sharpest histograms of the positions;
  // true (two-player recordings), the fewest places (positions split where they lie at least
  // min_place_gap apart along an axis), then the least spread within them. Histograms of
  // bins near a place's own spread can favour a grid's diagonal (a 3x3 board seen as 5x5).
  bool fewest_places = false;
};

/// A recording of two players (their hands reach in from both sides of a board surface):
/// what lies on the board's footprint is on the grid, what lies beside it is off the board,
/// on the left or the right player's side (as the camera sees it). Off the board, a player's
/// supply is where pieces wait at the first state, the put-aside place where pieces arrive
/// during play. Coordinates are segmentation's in-plane (u, v) (plane_axes: u along the
/// camera's x on the table).
struct TableSides {
  bool two_player = false;
  Vec3 u_axis, v_axis;                   // plane_axes of the table plane
  std::array<double, 4> board_box{};     // the board surface's footprint u0, u1, v0, v1
  double spot_radius = 0;                // a piece this close to a supply spot stands on it
  double arm_length = 0;                 // a hand's footprint spans at least this (metres) to
                                         // be an arm: a piece lifted into the view's edge is not
  std::vector<std::pair<double, double>> supply_spots[2];  // (u, v) per side at the first state
  /// The side of a camera-frame point: 0 left of the board's centre, 1 right.
  int side(const Vec3& p) const;
  /// Whether a camera-frame point lies over the board's footprint.
  bool on_board(const Vec3& p) const;
  /// The off-board place of a camera-frame point off the board (kOffBoardNames' index).
  int off_place(const Vec3& p) const;
};
/// The players of a two-player recording, by side, and the off-board places: the supply
/// of side 0 and 1, then their put-aside places ("s"/"a" and the player's initial, the names
/// `games traces` gives).
inline const char* const kSideNames[2] = {"left", "right"};
inline const char* const kOffBoardNames[4] = {"sl", "sr", "al", "ar"};
inline bool off_board_supply(int k) { return k < 2; }
inline int off_board_side(int k) { return k % 2; }

/// The board: its axes in camera coordinates and the places along each axis.
struct Board {
  int dimensions = 1;              // 1 or 2
  Vec3 origin, x_axis, y_axis, z_axis;
  std::vector<double> singular_values;   // of the in-plane positions, largest first
  std::vector<double> x_centres, y_centres;  // place centres along each axis, board metres
  std::vector<int> x_numbers, y_numbers;     // the number of each place (1-based, ordered)
  KChoice x_choice, y_choice;
  /// Board coordinates (metres) of a camera-frame point.
  Vec3 to_board(const Vec3& p) const;
  /// Place number along x (and y) of a board-frame position: the nearest centre's number.
  int x_place(double bx) const;
  int y_place(double by) const;
  TableSides sides;                // two-player recordings only (sides.two_player)
  /// The place of a camera-frame foot: grid numbers (x, y), or (-(k + 1), 0) for the
  /// off-board place k of a two-player recording.
  std::pair<int, int> place(const Vec3& foot) const;
};

/// The share of the pitch by which a place's centre may lie off the lattice its number puts
/// it on: the places' spacing-based numbers need every centre within it, and a two-player
/// grid is extended only over centres within it.
inline constexpr double kLatticeSlack = 0.2;

/// Places no piece visited, between found ones: where the numbers (ascending) skip one, the
/// skipped place is put in, at the centre the least-squares line of centre against number
/// (every numbered place's) gives it, and numbered. Consecutive numbers are left as they are.
void fill_lattice(std::vector<double>& centres, std::vector<int>& numbers);

/// Discovers the board from piece positions (camera frame) seen in game states and the
/// table normal (towards the camera). Throws std::runtime_error when there are no positions.
Board discover_board(const std::vector<Vec3>& positions, const Vec3& normal,
                     const BoardParams& params);

}  // namespace onlooker::vision
