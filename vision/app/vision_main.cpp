// `vision`: thin CLI over onlooker_vision. `vision extract DIR -o OUT` turns a recording
// into observations for `ilp`; `vision inspect FRAME.pcd` shows what one frame contains.
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

#include <CLI/CLI.hpp>

#include "onlooker/vision/extract.hpp"
#include "onlooker/vision/output.hpp"
#include "onlooker/vision/report.hpp"
#include "onlooker/logic/progress.hpp"

using namespace onlooker::vision;

namespace {

// "A:B" -> two numbers (either may be empty: open end).
bool parse_range(const std::string& text, double& a, double& b, bool& has_a, bool& has_b) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) return false;
  try {
    const std::string l = text.substr(0, colon), r = text.substr(colon + 1);
    has_a = !l.empty(), has_b = !r.empty();
    size_t used = 0;
    if (has_a && (a = std::stod(l, &used), used != l.size())) return false;
    if (has_b && (b = std::stod(r, &used), used != r.size())) return false;
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

void add_segment_flags(CLI::App& app, SegmentParams& p, std::vector<std::string>& crops) {
  // Read as text so that --help shows the choices and a wrong value names them.
  app.add_option_function<std::string>(
         "--segment",
         [&p](const std::string& v) { p.segment_by = v == "geometry" ? SegmentBy::Geometry : SegmentBy::Colour; },
         "what makes one object: colour (the games' pieces: one colour class each, textured objects "
         "joined by their borders) or geometry (real table-top scenes: one connected surface above "
         "the table, cut at concave edges, whatever its texture or shading); default colour")
      ->transform(CLI::IsMember({"colour", "geometry"}, CLI::ignore_case));
  app.add_option("--crease-angle", p.crease_angle,
                 "geometry: a concave edge bending at least this many degrees parts two objects (a box on a "
                 "box bends 90)")
      ->capture_default_str();
  app.add_option("--min-depth", p.min_depth, "pass-through: nearest camera z kept, metres")->capture_default_str();
  app.add_option("--max-depth", p.max_depth, "pass-through: farthest camera z kept, metres")->capture_default_str();
  app.add_option("--crop-x", crops[0], "manual pass-through on camera x, A:B metres");
  app.add_option("--crop-y", crops[1], "manual pass-through on camera y, A:B metres");
  app.add_option("--crop-z", crops[2], "manual pass-through on camera z, A:B metres");
  app.add_flag("!--no-auto-crop", p.auto_work_area,
               "keep every object above the plane, not only those over the table's footprint");
  app.add_option("--work-area-margin", p.work_area_margin, "margin around the table footprint, metres")->capture_default_str();
  app.add_option("--plane-distance", p.plane_distance, "RANSAC inlier distance to the table plane, metres (at least: with the camera scale, "
                 "3 sigma of the depth noise at the table's far end)")->capture_default_str();
  app.add_option("--plane-stride", p.plane_stride, "RANSAC uses every n-th pixel in each direction")->capture_default_str();
  app.add_option("--plane-iterations", p.plane_iterations, "RANSAC iterations")->capture_default_str();
  app.add_option("--min-plane-fraction", p.min_plane_fraction, "least share of sampled points on the plane")->capture_default_str();
  app.add_option("--min-height", p.min_height, "object points are at least this high above the plane, metres (and, with the camera "
                 "scale, 3 sigma(z) of the depth noise at their depth z)")->capture_default_str();
  app.add_option("--max-height", p.max_height, "... and at most this high, metres")->capture_default_str();
  app.add_option("--min-saturation", p.min_saturation, "HSV: below this saturation a colour is white/grey/black")->capture_default_str();
  app.add_option("--min-value", p.min_value, "HSV: below this value a colour is black")->capture_default_str();
  app.add_option("--cluster-tolerance", p.cluster_tolerance, "largest 3-D gap inside one cluster, metres (at least: with the camera scale, 2.5 pixel "
                 "widths plus 4 sigma(z) at the point's depth z)")->capture_default_str();
  app.add_option("--min-points", p.min_points,
                 "smallest cluster kept, points (0: the points 5.8 cm^2 at the table's distance show, 40 at most and "
                 "20 at least: 40 at 320x240 and 262 px a metre away; 40 with --no-world-scale)")->capture_default_str();
  app.add_option("--max-objects", p.max_objects,
                 "a frame with more objects than this is no game's: skipped with a warning (an "
                 "error with --strict)")
      ->capture_default_str();
  app.add_flag("!--keep-hand", p.remove_hand, "do not remove large clusters touching the image border");
  app.add_option("--border-margin", p.border_margin, "hand/arm: clusters within this many pixels of the border")->capture_default_str();
  app.add_option("--hand-min-points", p.hand_min_points,
                 "hand/arm: ... with at least this many points, counted for a 525 px camera 1 m away (11 cm^2; "
                 "scaled by (focal / distance)^2 to the camera, by the frame size with --no-world-scale)")->capture_default_str();
  app.add_option("--hand-min-extent", p.hand_min_extent, "hand/arm: ... or at least this long, metres")->capture_default_str();
  app.add_option("--mixed-colour-border", p.mixed_colour_border,
                 "clusters of two colours whose border is this share of the smaller one's pixels are one "
                 "textured object (0: off)")->capture_default_str();
  app.add_option("--surface-min-extent", p.surface_min_extent, "board: clusters wider than this, metres...")->capture_default_str();
  app.add_option("--surface-max-height", p.surface_max_height, "board: ... and lower than this, metres")->capture_default_str();
}

void add_source_flags(CLI::App& app, SourceOptions& o) {
  app.add_option("--format", o.format,
                 "recording format: pcd (a folder of .pcd frames), tum (TUM RGB-D: rgb.txt, depth.txt, "
                 "rgb/, depth/), or auto (tum when rgb.txt and depth.txt are there, pcd when .pcd files are)")
      ->check(CLI::IsMember({"auto", "pcd", "tum"}))->capture_default_str();
  app.add_option("--camera", o.camera,
                 "tum: intrinsics, a camera file (JSON: width, height, fx, fy, cx, cy[, depth_scale]) or a "
                 "preset ros, fr1, fr2, fr3 (default: DIR/camera.json, else ros)");
  app.add_option("--max-time-difference", o.max_time_difference,
                 "tum: colour and depth images this many seconds apart or more do not pair")->capture_default_str();
}

void add_scene_flags(CLI::App& app, SceneParams& s) {
  app.add_option("--on-tolerance", s.on_tolerance, "A is on B when A's bottom is this close to B's top, metres (at least: extract raises it to 2 "
                 "pixel widths at the table plus 3 sigma of the depth noise)")->capture_default_str();
  app.add_option("--min-piece-width", s.min_piece_width,
                 "a piece is at least this wide, metres (narrower objects, like a pole above a "
                 "stack, are fixtures; "
                 "a narrower part rising above a piece, a pole's tip, is cut off it)")
      ->capture_default_str();
}

// The camera scale's flags: extract and inspect measure it alike.
void add_scale_flags(CLI::App& app, ScaleOptions& o) {
  app.add_option("--focal", o.focal,
                 "camera scale: focal length, pixels (0: the recording's camera, else fitted to "
                 "the points)")
      ->capture_default_str();
  app.add_option(
         "--depth-noise", o.depth_noise,
         "camera scale: k of the depth noise sigma(z) = k z^2, metres at z metres (0: estimated "
         "from "
         "the table's plane-fit residuals; a Kinect: 1.425e-3, Khoshelham and Elberink 2012)")
      ->capture_default_str();
  app.add_flag(
      "!--no-world-scale", o.world_scale,
      "thresholds exactly as given, in pixels and frames (default: measured on the first frame, "
      "the "
      "camera's focal length, the table's distance and the depth noise raise them to the world)");
}

bool apply_crops(const std::vector<std::string>& crops, SegmentParams& p) {
  std::optional<std::array<double, 2>>* targets[] = {&p.crop_x, &p.crop_y, &p.crop_z};
  const char* names[] = {"--crop-x", "--crop-y", "--crop-z"};
  for (int i = 0; i < 3; ++i) {
    if (crops[i].empty()) continue;
    double a = -1e9, b = 1e9;
    bool ha, hb;
    if (!parse_range(crops[i], a, b, ha, hb) || a > b) {
      std::cerr << "vision: error: " << names[i] << " expects A:B with A <= B, got '" << crops[i] << "'\n";
      return false;
    }
    *targets[i] = std::array<double, 2>{a, b};
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vision: watch RGB-D recordings of a game and write what was seen as clauses.\n"
               "  vision extract clouds/ -o observations/   a recording (organized .pcd frames, or TUM RGB-D)\n"
               "  vision inspect clouds/frame_000000.pcd    one frame: plane, objects, graph\n"
               "  vision inspect tum_folder/ --frame 10     frame 10 of a recording\n"
               "  vision report observations/ -o report.html  what was seen and learned, as one web page"};
  app.require_subcommand(1);

  ExtractOptions opt;
  std::vector<std::string> crops(3);
  std::string dir, out_dir, frames;
  bool quiet = false, force = false, verbose = false;
  auto* ex = app.add_subcommand("extract",
      "Segment every frame, track the pieces, find the game states and the board, and write\n"
      "OUT/clauses.json (for `ilp learn kb/games.pl OUT/clauses.json`), OUT/clauses.pl,\n"
      "OUT/states.json and OUT/graphs/state_NNN.dot.\n"
      "Example: vision extract recordings/hanoi3 -o obs/hanoi3 --frames 0:600");
  ex->add_option("dir", dir, "the recording: a folder of .pcd frames (names sort in frame order) or a TUM "
                             "RGB-D folder (see --format)")->required();
  add_source_flags(*ex, opt.source);
  ex->add_option("-o,--out", out_dir, "output folder (written whole or not at all)")->required();
  ex->add_flag("--force", force, "replace an earlier output folder of vision extract (never the recording)");
  ex->add_option("--frames", frames, "A:B use frames A (inclusive) to B (exclusive) in name order");
  ex->add_flag("-q,--quiet", quiet, "no progress bar or summary");
  ex->add_flag("-v,--verbose", verbose, "print every track (colour, frames seen, resting, how far it moved)");
  bool no_goal = false;
  ex->add_flag("--no-goal", no_goal,
               "write no goal/1 examples (free play: the recording does not end where the game is won); "
               "start/1 examples are still written");
  ex->add_flag("--drawn", opt.drawn,
               "a recording of two players (hands from both sides of the board) ended drawn: draw/1 for the "
               "final state (default: wins/2 for the player of the last move)");
  bool trace = false;
  ex->add_flag("--trace", trace,
               "print, per frame, every object with its track and whether the frame is quiet (every piece "
               "resting and still) and why not: for tuning thresholds on new data");
  ex->add_flag("--strict", opt.strict,
               "a frame that cannot be used (unreadable; all NaN, out of range, no table, too many "
               "clusters or "
               "objects) is an error (default: skip it with a warning, kept in states.json)");
  ex->add_option("-j,--threads", opt.threads, "threads segmenting frames")->capture_default_str();
  add_segment_flags(*ex, opt.segment, crops);
  add_scene_flags(*ex, opt.scene);
  ex->add_option("--voxel", opt.track.voxel, "tracking: voxel edge of the overlap affinity, metres")->capture_default_str();
  ex->add_option("--min-overlap", opt.track.min_overlap, "tracking: IoU below this is no overlap")->capture_default_str();
  ex->add_option("--gate", opt.track.gate, "tracking: centroid distance allowed without overlap, metres")->capture_default_str();
  ex->add_option("--reacquire-gate", opt.track.reacquire_gate, "tracking: distance allowed to re-find a hidden piece, metres")->capture_default_str();
  ex->add_option("--still-distance", opt.scene.still_distance, "states: per-frame motion of a still piece, metres (at least: extract raises it to a pixel's "
                 "width at the table plus 2 sigma of the depth noise)")->capture_default_str();
  ex->add_option("--move-distance", opt.scene.move_distance, "states: displacement that is a move, metres")->capture_default_str();
  ex->add_option("--stable-frames", opt.scene.stable_frames,
                 "states: still resting frames in a row (0: --stable-time at --fps when a hand is seen, at least 2; "
                 "2 when pieces move by themselves)")->capture_default_str();
  ex->add_option("--stable-time", opt.scene.stable_time,
                 "states: with a hand in view, a rest lasts at least this long, seconds (two frames at 30 fps)")
      ->capture_default_str();
  ex->add_option("--fps", opt.scale.fps,
                 "frames per second of the recording (PCD folders carry no time; OpenNI's Kinect runs at 30)")
      ->capture_default_str();
  ex->add_option("--min-piece-points", opt.scene.min_piece_points,
                 "a piece seen in fewer points (median over the states) is too small for the camera: the "
                 "recording is refused with an error (0: never refuse)")->capture_default_str();
  add_scale_flags(*ex, opt.scale);
  ex->add_option("--min-track-frames", opt.scene.min_track_frames, "tracks seen in fewer frames are noise")->capture_default_str();
  ex->add_option("--min-visible-share", opt.scene.min_visible_share,
                 "a piece is seen in at least this share of the frames")->capture_default_str();
  ex->add_option("--min-piece-height", opt.scene.min_piece_height,
                 "a piece is at least this tall, metres (holes and board marks are not)")
      ->capture_default_str();
  ex->add_option("--attribute-resolution", opt.scene.attribute_resolution_mm,
                 "pieces' sizes and heights this close (mm) are one value: the measurement noise (at least: "
                 "extract raises it to half a pixel's width, for heights a pixel's, plus a sigma of the depth noise "
                 "at the table)")
      ->capture_default_str();
  ex->add_flag("--all-objects-are-pieces", opt.scene.all_objects_are_pieces,
               "every tracked object is a piece (default: only those that change place)");
  ex->add_option("--dimension-ratio", opt.board.dimension_ratio, "board: 2-D when s2/s1 exceeds this")->capture_default_str();
  ex->add_option("--k-max", opt.board.k_max, "board: most places tried per axis")->capture_default_str();
  ex->add_option("--k-method", opt.board.k_method, "board: elbow or silhouette")
      ->check(CLI::IsMember({"elbow", "silhouette"}))->capture_default_str();
  ex->add_option("--elbow-min-drop", opt.board.elbow_min_drop, "board: least error ratio that is an elbow")->capture_default_str();
  ex->add_option("--position-noise", opt.board.noise, "board: noise of piece positions, metres (at least: extract raises it to half a pixel's width "
                 "at the table plus a sigma of the depth noise)")->capture_default_str();
  ex->add_option("--min-place-gap", opt.board.min_place_gap,
                 "board: places are at least this far apart, metres (0: 3/4 of the narrowest piece's width)")
      ->capture_default_str();

  ExtractOptions inspect_opt;
  std::vector<std::string> inspect_crops(3);
  std::string frame_path;
  size_t inspect_index = 0;
  auto* in = app.add_subcommand("inspect", "Segment one frame and print its plane, objects and graph.\n"
                                           "Example: vision inspect clouds/frame_000000.pcd\n"
                                           "         vision inspect tum_folder/ --frame 10");
  in->add_option("frame", frame_path, "an organized .pcd file, or a recording folder (with --frame)")->required();
  in->add_option("--frame", inspect_index, "of a recording folder: the frame, numbered from 0 in time order")
      ->capture_default_str();
  add_source_flags(*in, inspect_opt.source);
  add_segment_flags(*in, inspect_opt.segment, inspect_crops);
  add_scene_flags(*in, inspect_opt.scene);
  add_scale_flags(*in, inspect_opt.scale);

  ReportOptions report_opt;
  std::string report_out;
  bool report_quiet = false;
  auto* rep = app.add_subcommand("report",
      "Write one self-contained HTML page (pictures and styles inline; it opens offline) of what\n"
      "vision extract saw and, when given, what ilp learn made of it and how games check and\n"
      "games play judged it: the timeline, every state's frame with its pieces outlined, its\n"
      "semantic graph and board, the board's discovery, the rules, the check, the warnings.\n"
      "Example: vision report obs/ -o report.html --recording rec/ --theory theory.pl --check check.json");
  rep->add_option("obs", report_opt.obs_dir, "the output folder of vision extract")->required();
  rep->add_option("-o,--out", report_out, "the HTML file (written whole or not at all)")->required();
  rep->add_option("--theory", report_opt.theory_path, "the theory ilp learn wrote (.pl, or its --json)");
  rep->add_option("--kb", report_opt.kb_path,
                  "the shared background the theory was learned with (kb/games.pl): list the examples each "
                  "rule proves");
  rep->add_option("--recording", report_opt.recording_dir, "the recording, for the states' pictures");
  add_source_flags(*rep, report_opt.source);
  rep->add_option("--check", report_opt.check_path, "the output of games check ... --json");
  rep->add_option("--play", report_opt.play_path, "the output of games play ... --json");
  rep->add_option("--picture-width", report_opt.picture_width,
                  "pictures wider than this many pixels are scaled down by a whole factor")
      ->check(CLI::PositiveNumber)->capture_default_str();
  rep->add_flag("-q,--quiet", report_quiet, "no summary line");

  CLI11_PARSE(app, argc, argv);

  try {
    if (in->parsed()) {
      if (!apply_crops(inspect_crops, inspect_opt.segment)) return 2;
      std::cout << inspect_frame(frame_path, inspect_opt, inspect_index);
      return 0;
    }
    if (rep->parsed()) {
      ReportSummary r;
      try {
        r = write_report(report_opt, report_out);
      } catch (const std::exception& e) {  // messages of bad input already say "FILE: error: ..."
        const std::string what = e.what();
        std::cerr << (what.find(": error: ") != std::string::npos ? what : "vision: error: " + what) << "\n";
        return 1;
      }
      if (!report_quiet)
        std::fprintf(stderr, "%s: %zu states (%zu pictures), %zu rules, %zu warnings, %.1f KB\n", report_out.c_str(),
                     r.states, r.pictures, r.rules, r.warnings, r.bytes / 1024.0);
      return 0;
    }
    if (!apply_crops(crops, opt.segment)) return 2;
    if (!frames.empty()) {
      double a = 0, b = -1;
      bool ha, hb;
      if (!parse_range(frames, a, b, ha, hb) || a < 0 || (hb && b <= a)) {
        std::cerr << "vision: error: --frames expects A:B with 0 <= A < B, got '" << frames << "'\n";
        return 2;
      }
      opt.first_frame = static_cast<int>(a);
      opt.last_frame = hb ? static_cast<int>(b) : -1;
    }
    auto bar = std::make_shared<onlooker::logic::ProgressBar>("segmenting", !quiet);
    if (bar->shown()) opt.progress = [bar](size_t done, size_t total) { bar->update(done, total); };
    opt.warn = [bar](const std::string& m) {
      bar->clear_line();
      std::fprintf(stderr, "vision: warning: %s\n", m.c_str());
    };
    if (trace) opt.trace = [](const std::string& m) { std::fprintf(stderr, "%s\n", m.c_str()); };
    check_output(out_dir, force, dir);  // fail fast, before minutes of work
    opt.goal_examples = !no_goal;
    Extraction x = extract(dir, opt);
    write_output(x, out_dir, force, dir);
    if (verbose)
      for (const auto& n : x.notes) std::fprintf(stderr, "%s\n", n.c_str());
    if (!quiet) {
      std::fprintf(
          stderr,
          "%zu frames (%zu skipped), %zu pieces, %zu states, %zu moves, %d-D board with %zu x %zu "
          "places; %.2f s (%.1f frames/s)\n",
          x.frame_names.size(), x.skipped.size(), x.pieces.size(), x.states.size(), x.moves.size(),
          x.board.dimensions, x.board.x_centres.size(),
          x.board.dimensions == 2 ? x.board.y_centres.size() : size_t(1), x.seconds_total,
          x.frame_names.size() / std::max(1e-9, x.seconds_total));
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "vision: error: " << e.what() << "\n";
    return 1;
  }
}
