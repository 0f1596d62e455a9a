// The drawings of `vision report` (see report_draw.hpp). Every drawing is a string of SVG
// whose text goes through html_escape; coordinates are in the SVG's own units and CSS
// scales the drawing to the page.
#include "report_draw.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "onlooker/vision/png.hpp"
#include "onlooker/vision/report.hpp"

namespace onlooker::vision::report {

namespace {

using States = obs::States;

const States::Piece* find_piece(const States& s, const std::string& name) {
  for (const auto& p : s.pieces)
    if (p.name == name) return &p;
  return nullptr;
}

std::string hex(int r, int g, int b) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", std::clamp(r, 0, 255), std::clamp(g, 0, 255),
                std::clamp(b, 0, 255));
  return buf;
}

// Dark text on light pieces, light text on dark ones.
bool is_light(const std::array<int64_t, 3>& rgb) {
  return 0.299 * rgb[0] + 0.587 * rgb[1] + 0.114 * rgb[2] > 140;
}

std::string text_el(double x, double y, const std::string& text, const std::string& cls,
                    const char* anchor = "middle") {
  return "<text x=\"" + num(x, 1) + "\" y=\"" + num(y, 1) + "\" class=\"" + cls +
         "\" text-anchor=\"" + anchor + "\">" + html_escape(text) + "</text>";
}

std::string open_svg(double w, double h, const std::string& cls, const std::string& label) {
  return "<svg class=\"" + cls + "\" viewBox=\"0 0 " + num(w, 1) + " " + num(h, 1) + "\" width=\"" +
         num(w, 0) + "\" height=\"" + num(h, 0) + "\" role=\"img\" aria-label=\"" +
         html_escape(label) + "\">";
}

// Place centres along an axis (the places' numbers are 1..n in centre order).
std::vector<double> centres(const std::vector<States::Place>& ps) {
  std::vector<double> c;
  for (const auto& p : ps) c.push_back(p.centre);
  return c;
}

// The board's area: its place centres and every position a piece had, grown by the largest
// piece's size (`size`, 0.03 m when no piece has one).
struct Extent {
  double x0, x1, y0, y1, size;
};

Extent board_extent(const States& s) {
  double size = 0;
  for (const auto& p : s.pieces) size = std::max(size, p.size_mm / 1000.0);
  if (size <= 0) size = 0.03;
  double x0 = std::numeric_limits<double>::max(), x1 = -x0, y0 = x0, y1 = -x0;
  auto grow = [&](double x, double y) {
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  };
  for (const auto& p : s.board.x_places)
    if (s.two_d())
      for (const auto& q : s.board.y_places) grow(p.centre, q.centre);
    else
      grow(p.centre, 0);
  for (const auto& t : s.states)
    for (const auto& p : t.pieces) grow(p.position[0], p.position[1]);
  if (x0 > x1) x0 = -0.1, x1 = 0.1, y0 = -0.05, y1 = 0.05;
  return {x0 - size, x1 + size, y0 - size, y1 + size, size};
}

}  // namespace

std::string num(double v, int digits) {
  if (!std::isfinite(v)) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

std::string piece_colour(const States& s, const std::string& name) {
  const States::Piece* p = find_piece(s, name);
  if (!p) return "#999999";
  return hex(static_cast<int>(p->rgb[0]), static_cast<int>(p->rgb[1]), static_cast<int>(p->rgb[2]));
}

std::string timeline_svg(const States& s) {
  const double w = 960, left = 10, right = 10, span = w - left - right;
  // The recording's frames looked at (states and warnings number frames in the recording).
  const double first = static_cast<double>(s.frames.range_first);
  const double frames = std::max<double>(1, static_cast<double>(s.frames.range_end) - first);
  auto x = [&](double f) { return left + span * std::clamp(f - first, 0.0, frames) / frames; };
  std::string out = open_svg(w, 96, "timeline", "timeline of the recording");
  out += "<rect x=\"" + num(left) + "\" y=\"8\" width=\"" + num(span) +
         "\" height=\"16\" class=\"tl-frames\">"
         "<title>" +
         html_escape(std::to_string(s.frames.count) + " frames, " + s.frames.first + " to " +
                     s.frames.last) +
         "</title></rect>";
  out += text_el(left, 36, "frame " + std::to_string(s.frames.range_first), "tl-axis", "start");
  out += text_el(w - right, 36, "frame " + std::to_string(s.frames.range_end), "tl-axis", "end");
  // Skipped frames: a red mark each over the frames' bar, linked to its warning.
  for (const auto& wn : s.warnings) {
    if (!wn.skipped || !wn.frame) continue;
    const std::string f = std::to_string(*wn.frame);
    const double a = x(static_cast<double>(*wn.frame)), b = x(static_cast<double>(*wn.frame) + 1);
    out += "<a href=\"#warning-frame-" + f + "\"><rect id=\"frame-" + f + "\" x=\"" + num(a, 1) +
           "\" y=\"4\" width=\"" + num(std::max(2.0, b - a), 1) +
           "\" height=\"24\" class=\"tl-skip\"><title>" + html_escape(wn.message) +
           "</title></rect></a>";
  }
  std::map<int64_t, const States::Move*> move_into;
  for (const auto& m : s.moves) move_into[m.state] = &m;
  for (size_t i = 0; i < s.states.size(); ++i) {
    const auto& st = s.states[i];
    const double a = x(static_cast<double>(st.first_frame)),
                 b = x(static_cast<double>(st.last_frame + 1));
    const std::string tip = "state " + std::to_string(st.index) + ": quiet frames " +
                            std::to_string(st.first_frame) + "-" + std::to_string(st.last_frame) +
                            ", picture of frame " + std::to_string(st.frame);
    out += "<a href=\"#state-" + std::to_string(st.index) + "\"><rect x=\"" + num(a, 1) +
           "\" y=\"42\" width=\"" + num(std::max(1.0, b - a), 1) +
           "\" height=\"18\" class=\"tl-state\"><title>" + html_escape(tip) + "</title></rect></a>";
    const double f = x(static_cast<double>(st.frame) + 0.5);
    out += "<line x1=\"" + num(f, 1) + "\" y1=\"40\" x2=\"" + num(f, 1) +
           "\" y2=\"62\" class=\"tl-pick\"/>";
    auto mv = move_into.find(static_cast<int64_t>(st.index));
    if (mv != move_into.end() && i > 0) {
      const auto& prev = s.states[i - 1];
      const double m0 = x(static_cast<double>(prev.last_frame + 1)),
                   m1 = x(static_cast<double>(st.first_frame));
      const auto& m = *mv->second;
      std::string what = "move into state " + std::to_string(st.index) + ": " + m.piece + " from " +
                         std::to_string(m.from_x) +
                         (s.two_d() ? "," + std::to_string(m.from_y) : "") + " to " +
                         std::to_string(m.to_x) + (s.two_d() ? "," + std::to_string(m.to_y) : "");
      out += "<rect x=\"" + num(m0, 1) + "\" y=\"66\" width=\"" + num(std::max(1.0, m1 - m0), 1) +
             "\" height=\"14\" class=\"tl-move\"><title>" + html_escape(what) + "</title></rect>";
    }
  }
  out += text_el(left, 92,
                 "grey: frames; red: frames skipped; green: quiet runs chosen as states (the line: "
                 "the frame pictured); orange: moves",
                 "tl-axis", "start");
  return out + "</svg>";
}

std::string graph_svg(const States& s, const States::State& st) {
  // Columns: the occupied places in place order; rows: the level in the place's stack.
  std::map<std::pair<int64_t, int64_t>, std::vector<std::string>> stacks;
  for (const auto& c : st.representation)
    if (!c.stack.empty()) stacks[{c.y, c.x}] = c.stack;
  std::map<std::string, std::pair<size_t, size_t>> at;  // node -> (column, level)
  size_t col = 0, levels = 1;
  for (const auto& [key, stack] : stacks) {
    for (size_t l = 0; l < stack.size(); ++l) at[stack[l]] = {col, l};
    levels = std::max(levels, stack.size());
    ++col;
  }
  for (const auto& n : st.graph.nodes)  // pieces in no place's stack get a column of their own
    if (n != "board" && !at.count(n)) at[n] = {col++, 0};
  const double nw = 78, nh = 24, gap = 14, vgap = 16;
  const size_t cols = std::max<size_t>(1, col);
  const double w = cols * (nw + gap) + gap, board_y = 12 + levels * (nh + vgap), h = board_y + 34;
  auto cx = [&](size_t c) { return gap + c * (nw + gap) + nw / 2; };
  auto top = [&](size_t l) { return board_y - (l + 1) * (nh + vgap) + vgap; };
  std::string out = open_svg(w, h, "graph", "semantic graph of state " + std::to_string(st.index));
  out += "<rect x=\"4\" y=\"" + num(board_y, 1) + "\" width=\"" + num(w - 8, 1) +
         "\" height=\"24\" class=\"g-board\"/>";
  out += text_el(w / 2, board_y + 16, "board", "g-label");
  for (const auto& [a, b] : st.graph.contact) {
    if (!at.count(a) || !at.count(b)) continue;
    const auto [ca, la] = at[a];
    const auto [cb, lb] = at[b];
    const double x1 = cx(ca), y1 = top(la) + nh / 2, x2 = cx(cb), y2 = top(lb) + nh / 2;
    out += "<path d=\"M" + num(x1, 1) + " " + num(y1, 1) + " Q" + num((x1 + x2) / 2, 1) + " " +
           num(std::min(y1, y2) - 20, 1) + " " + num(x2, 1) + " " + num(y2, 1) +
           "\" class=\"g-contact\"><title>" + html_escape(a + " touches " + b) + "</title></path>";
  }
  for (const auto& [a, b] : st.graph.on) {
    if (!at.count(a)) continue;
    const auto [ca, la] = at[a];
    const double x1 = cx(ca), y1 = top(la) + nh;
    double x2 = x1, y2 = board_y;
    if (b != "board") {
      if (!at.count(b)) continue;
      const auto [cb, lb] = at[b];
      x2 = cx(cb), y2 = top(lb);
    }
    out += "<line x1=\"" + num(x1, 1) + "\" y1=\"" + num(y1, 1) + "\" x2=\"" + num(x2, 1) +
           "\" y2=\"" + num(y2, 1) + "\" class=\"g-on\" marker-end=\"url(#arrow)\"><title>" +
           html_escape(a + " on " + b) + "</title></line>";
  }
  for (const auto& [name, pos] : at) {
    const States::Piece* p = find_piece(s, name);
    const double x = cx(pos.first) - nw / 2, y = top(pos.second);
    out += "<rect x=\"" + num(x, 1) + "\" y=\"" + num(y, 1) + "\" width=\"" + num(nw) +
           "\" height=\"" + num(nh) + "\" rx=\"10\" class=\"g-node\" fill=\"" +
           piece_colour(s, name) + "\"/>";
    out += text_el(x + nw / 2, y + 16, name, p && !is_light(p->rgb) ? "g-label light" : "g-label");
  }
  return out + "</svg>";
}

std::string board_svg(const States& s, const States::State* st) {
  const auto xs = centres(s.board.x_places);
  const auto ys = s.two_d() ? centres(s.board.y_places) : std::vector<double>{0.0};
  const Extent e = board_extent(s);
  const double size = e.size, x0 = e.x0, x1 = e.x1, y0 = e.y0, y1 = e.y1;
  const double px = 300 / std::max(1e-6, x1 - x0);  // pixels per metre
  const double w = 300, h = std::clamp((y1 - y0) * px, 60.0, 400.0) + 14;
  const double py = (h - 14) / (y1 - y0);
  auto X = [&](double x) { return (x - x0) * px; };
  auto Y = [&](double y) { return (y1 - y) * py; };  // board y up, SVG y down
  std::string out = open_svg(w, h, "board",
                             st ? "the board from above in state " + std::to_string(st->index)
                                : "every piece position of every state, from above");
  out += "<rect x=\"0\" y=\"0\" width=\"" + num(w) + "\" height=\"" + num(h - 14, 1) +
         "\" class=\"b-board\"/>";
  // Places: 1-D a mark per centre; 2-D the cells between the midpoints of the centres.
  auto bounds = [](const std::vector<double>& c, double lo, double hi) {
    std::vector<double> b{lo};
    for (size_t i = 1; i < c.size(); ++i) b.push_back((c[i - 1] + c[i]) / 2);
    b.push_back(hi);
    return b;
  };
  if (s.two_d()) {
    const auto bx = bounds(xs, x0, x1), by = bounds(ys, y0, y1);
    for (size_t i = 1; i + 1 < bx.size(); ++i)
      out += "<line x1=\"" + num(X(bx[i]), 1) + "\" y1=\"0\" x2=\"" + num(X(bx[i]), 1) +
             "\" y2=\"" + num(h - 14, 1) + "\" class=\"b-cell\"/>";
    for (size_t i = 1; i + 1 < by.size(); ++i)
      out += "<line x1=\"0\" y1=\"" + num(Y(by[i]), 1) + "\" x2=\"" + num(w) + "\" y2=\"" +
             num(Y(by[i]), 1) + "\" class=\"b-cell\"/>";
    for (size_t j = 0; j < ys.size(); ++j)
      out += text_el(3, Y(ys[j]) + 3, "y" + std::to_string(s.board.y_places[j].number), "b-place",
                     "start");
  }
  for (size_t i = 0; i < xs.size(); ++i) {
    out += text_el(X(xs[i]), h - 3,
                   (s.two_d() ? "x" : "place ") + std::to_string(s.board.x_places[i].number),
                   "b-place");
    if (!s.two_d())
      out += "<line x1=\"" + num(X(xs[i]), 1) + "\" y1=\"0\" x2=\"" + num(X(xs[i]), 1) +
             "\" y2=\"" + num(h - 14, 1) + "\" class=\"b-cell\"/>";
  }
  if (!st) {
    for (const auto& t : s.states)
      for (const auto& p : t.pieces)
        out += "<circle cx=\"" + num(X(p.position[0]), 1) + "\" cy=\"" + num(Y(p.position[1]), 1) +
               "\" r=\"2.5\" fill=\"" + piece_colour(s, p.name) + "\" class=\"b-dot\"><title>" +
               html_escape(p.name + " in state " + std::to_string(t.index)) + "</title></circle>";
    return out + "</svg>";
  }
  // Lower pieces first, so the top of a stack is drawn last (Hanoi's disks nest as rings).
  std::vector<const States::PiecePlace*> order;
  for (const auto& p : st->pieces) order.push_back(&p);
  std::stable_sort(order.begin(), order.end(),
                   [](auto* a, auto* b) { return a->position[2] < b->position[2]; });
  std::map<std::pair<int64_t, int64_t>, const States::PiecePlace*> top_of;
  for (const auto* p : order) top_of[{p->x, p->y}] = p;
  for (const auto* p : order) {
    const States::Piece* info = find_piece(s, p->name);
    const double r = std::max(3.0, (info ? info->size_mm / 1000.0 : size) / 2 * px);
    const std::string place =
        "place " + std::to_string(p->x) + (s.two_d() ? "," + std::to_string(p->y) : "");
    out += "<circle cx=\"" + num(X(p->position[0]), 1) + "\" cy=\"" + num(Y(p->position[1]), 1) +
           "\" r=\"" + num(r, 1) + "\" fill=\"" + piece_colour(s, p->name) +
           "\" class=\"b-piece\"><title>" + html_escape(p->name + " at " + place) +
           "</title></circle>";
  }
  for (const auto& [key, p] : top_of) {
    const States::Piece* info = find_piece(s, p->name);
    out += text_el(X(p->position[0]), Y(p->position[1]) + 3, p->name,
                   info && !is_light(info->rgb) ? "b-label light" : "b-label");
  }
  return out + "</svg>";
}

namespace {

// An error curve: sse[k-1] for k places, log scale, the chosen k marked.
std::string curve(const std::vector<double>& sse, size_t chosen, const std::string& axis, double x,
                  double w, double h) {
  std::string out = "<g transform=\"translate(" + num(x, 1) + ",0)\">";
  out += text_el(w / 2, 12, axis + ": error by number of places k", "d-title");
  if (sse.empty()) return out + text_el(w / 2, h / 2, "no curve", "d-axis") + "</g>";
  double lo = std::numeric_limits<double>::max(), hi = 0;
  for (double v : sse)
    if (v > 0) lo = std::min(lo, v), hi = std::max(hi, v);
  if (hi <= 0) lo = hi = 1;
  const double l0 = std::log10(lo), l1 = std::max(l0 + 1e-9, std::log10(hi));
  const double top = 20, bottom = h - 18, left = 8, right = w - 8;
  auto X = [&](size_t k) {
    return left + (right - left) * (sse.size() > 1 ? double(k) / (sse.size() - 1) : 0.5);
  };
  auto Y = [&](double v) {
    return bottom - (bottom - top) * ((std::log10(std::max(v, lo)) - l0) / (l1 - l0));
  };
  std::string pts;
  for (size_t k = 0; k < sse.size(); ++k) pts += num(X(k), 1) + "," + num(Y(sse[k]), 1) + " ";
  out += "<polyline points=\"" + pts + "\" class=\"d-curve\"/>";
  for (size_t k = 0; k < sse.size(); ++k) {
    const bool pick = k + 1 == chosen;
    out += "<circle cx=\"" + num(X(k), 1) + "\" cy=\"" + num(Y(sse[k]), 1) + "\" r=\"" +
           (pick ? "4.5" : "2.5") + "\" class=\"" + (pick ? "d-pick" : "d-point") + "\"><title>" +
           html_escape("k = " + std::to_string(k + 1) + ": error " + num(sse[k], 6) + " m\u00b2") +
           "</title></circle>";
    out += text_el(X(k), h - 5, std::to_string(k + 1), pick ? "d-axis d-chosen" : "d-axis");
  }
  return out + "</g>";
}

}  // namespace

std::string discovery_svg(const States& s) {
  const double w = s.two_d() ? 720 : 480, h = 150;
  std::string out = open_svg(w, h, "discovery", "the board's dimensionality and place counts");
  // Singular values of the in-plane positions, as bars relative to the largest.
  const auto& sv = s.board.singular_values;
  out += text_el(110, 12, "singular values", "d-title");
  const double s1 = sv.empty() ? 1 : std::max(1e-12, sv[0]);
  for (size_t i = 0; i < sv.size() && i < 3; ++i) {
    const double bh = (h - 50) * std::clamp(sv[i] / s1, 0.0, 1.0);
    out += "<rect x=\"" + num(30 + i * 60.0) + "\" y=\"" + num(h - 30 - bh, 1) +
           "\" width=\"40\" height=\"" + num(bh, 1) + "\" class=\"d-bar\"><title>s" +
           std::to_string(i + 1) + " = " + num(sv[i], 4) + "</title></rect>";
    out +=
        text_el(50 + i * 60.0, h - 18, "s" + std::to_string(i + 1) + " " + num(sv[i], 3), "d-axis");
  }
  const std::string ratio = sv.size() > 1 ? num(sv[1] / s1, 3) : "0";
  out += text_el(110, h - 4,
                 "s2/s1 = " + ratio + ": " + std::to_string(s.board.dimensions) + "-D board",
                 "d-axis d-chosen");
  out += curve(s.board.x_sse, s.board.x_places.size(), "x", 230, 240, h);
  if (s.two_d()) out += curve(s.board.y_sse, s.board.y_places.size(), "y", 475, 240, h);
  return out + "</svg>";
}

std::string stacks_svg(const States& s, const std::vector<std::vector<std::string>>& places,
                       size_t columns) {
  columns = std::max<size_t>(1, std::min(columns, places.size()));
  size_t tallest = 1;
  for (const auto& p : places) tallest = std::max(tallest, p.size());
  if (columns < places.size() && tallest == 1) {
    // A grid of squares in the game's order, row by row from the bottom: (column, row).
    const double cell = 40;
    const size_t rows = (places.size() + columns - 1) / columns;
    std::string out =
        open_svg(columns * cell + 8, rows * cell + 8, "stacks", "a game state, square by square");
    for (size_t i = 0; i < places.size(); ++i) {
      const double x = 4 + (i % columns) * cell, y = 4 + (rows - 1 - i / columns) * cell;
      out += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(cell) +
             "\" height=\"" + num(cell) + "\" class=\"" +
             ((i % columns + i / columns) % 2 ? "s-light" : "s-dark") + "\"/>";
      out += text_el(x + 3, y + 10,
                     std::to_string(i % columns + 1) + "," + std::to_string(i / columns + 1),
                     "s-place", "start");
      if (places[i].empty()) continue;
      const std::string& name = places[i][0];
      const States::Piece* p = find_piece(s, name);
      out += "<circle cx=\"" + num(x + cell / 2) + "\" cy=\"" + num(y + cell / 2 + 4) +
             "\" r=\"12\" fill=\"" + piece_colour(s, name) + "\" class=\"s-piece\"/>";
      out += text_el(x + cell / 2, y + cell / 2 + 8, name,
                     p && !is_light(p->rgb) ? "s-label light" : "s-label");
    }
    return out + "</svg>";
  }
  const double cw = 64, bh = 16,
               rows = static_cast<double>((places.size() + columns - 1) / columns);
  const double cell_h = tallest * bh + 22, w = columns * cw + 8, h = rows * cell_h + 4;
  std::string out = open_svg(w, h, "stacks", "a game state, place by place");
  for (size_t i = 0; i < places.size(); ++i) {
    const double x = 4 + (i % columns) * cw, y = 4 + (i / columns) * cell_h, base = y + cell_h - 16;
    out += "<line x1=\"" + num(x + 4) + "\" y1=\"" + num(base, 1) + "\" x2=\"" + num(x + cw - 4) +
           "\" y2=\"" + num(base, 1) + "\" class=\"s-base\"/>";
    out += text_el(x + cw / 2, base + 12, std::to_string(i + 1), "s-place");
    for (size_t l = 0; l < places[i].size(); ++l) {
      const std::string& name = places[i][l];
      const States::Piece* p = find_piece(s, name);
      const double by = base - (l + 1) * bh;
      out += "<rect x=\"" + num(x + 6) + "\" y=\"" + num(by, 1) + "\" width=\"" + num(cw - 12) +
             "\" height=\"" + num(bh - 1) + "\" fill=\"" + piece_colour(s, name) +
             "\" class=\"s-piece\"/>";
      out +=
          text_el(x + cw / 2, by + 12, name, p && !is_light(p->rgb) ? "s-label light" : "s-label");
    }
  }
  return out + "</svg>";
}

Picture state_picture(const States& s, const States::State& st, const Frame& frame,
                      uint32_t max_width) {
  Picture pic;
  const auto& b = s.board;
  // Board coordinates of pixel i's point (false where the sensor had no return).
  auto board_at = [&](size_t i, double& bx, double& by, double& bz) {
    const double q[3] = {frame.xyz[i * 3] - b.origin[0], frame.xyz[i * 3 + 1] - b.origin[1],
                         frame.xyz[i * 3 + 2] - b.origin[2]};
    if (!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2])) return false;
    bx = q[0] * b.x_axis[0] + q[1] * b.x_axis[1] + q[2] * b.x_axis[2];
    by = q[0] * b.y_axis[0] + q[1] * b.y_axis[1] + q[2] * b.y_axis[2];
    bz = q[0] * b.z_axis[0] + q[1] * b.z_axis[1] + q[2] * b.z_axis[2];
    return true;
  };
  // The crop: the pixels over the board's area (its places and every position a piece had,
  // grown by the largest piece) up to the height of all pieces stacked; the whole frame when
  // no pixel is there.
  const Extent e = board_extent(s);
  double stacked = e.size;
  for (const auto& p : s.pieces) stacked += p.height_mm / 1000.0;
  uint32_t c0 = frame.width, r0 = frame.height, c1 = 0, r1 = 0;
  for (uint32_t v = 0; v < frame.height; ++v)
    for (uint32_t u = 0; u < frame.width; ++u) {
      double bx, by, bz;
      if (!board_at(static_cast<size_t>(v) * frame.width + u, bx, by, bz)) continue;
      if (bx < e.x0 || bx > e.x1 || by < e.y0 || by > e.y1 || bz < -e.size || bz > stacked)
        continue;
      c0 = std::min(c0, u), r0 = std::min(r0, v), c1 = std::max(c1, u), r1 = std::max(r1, v);
    }
  if (c0 > c1) c0 = 0, r0 = 0, c1 = frame.width - 1, r1 = frame.height - 1;
  // Room around it for the labels: a fifth of its width on every side.
  const uint32_t m = (c1 - c0) / 5 + 1;
  c0 = c0 > m ? c0 - m : 0, r0 = r0 > m ? r0 - m : 0;
  c1 = std::min(frame.width - 1, c1 + m), r1 = std::min(frame.height - 1, r1 + m);
  const uint32_t cw = c1 - c0 + 1, ch = r1 - r0 + 1;
  const uint32_t f = std::max<uint32_t>(
      1, (cw + std::max<uint32_t>(1, max_width) - 1) / std::max<uint32_t>(1, max_width));
  const uint32_t W = std::max<uint32_t>(1, cw / f), H = std::max<uint32_t>(1, ch / f);
  PngImage img;
  img.width = W, img.height = H, img.channels = 3, img.bit_depth = 8;
  img.pixels.assign(static_cast<size_t>(W) * H * 3, 0);
  // Which piece each picture pixel shows: the point at its block's centre, in the board
  // frame, inside the piece's box (its size across, its height up from its bottom) grown by
  // a tenth of its size on every side. The outline is a drawing aid, not a measurement.
  struct Box {
    const States::PiecePlace* at;
    const States::Piece* info;
    double half, grow;
    uint32_t u0, v0, u1, v1;
    size_t pixels = 0;
  };
  std::vector<Box> boxes;
  for (const auto& p : st.pieces) {
    const States::Piece* info = find_piece(s, p.name);
    if (!info) continue;
    const double size = info->size_mm / 1000.0;
    boxes.push_back({&p, info, size / 2, size / 10, W, H, 0, 0});
  }
  std::vector<int> label(static_cast<size_t>(W) * H, -1);
  for (uint32_t v = 0; v < H; ++v)
    for (uint32_t u = 0; u < W; ++u) {
      unsigned sum[3] = {0, 0, 0};
      for (uint32_t dv = 0; dv < f; ++dv)
        for (uint32_t du = 0; du < f; ++du) {
          const size_t i = static_cast<size_t>(r0 + v * f + dv) * frame.width + (c0 + u * f + du);
          for (int c = 0; c < 3; ++c) sum[c] += frame.rgb[i * 3 + c];
        }
      const size_t o = (static_cast<size_t>(v) * W + u) * 3;
      for (int c = 0; c < 3; ++c) img.pixels[o + c] = static_cast<uint8_t>(sum[c] / (f * f));
      double bx, by, bz;
      if (!board_at(static_cast<size_t>(r0 + v * f + f / 2) * frame.width + (c0 + u * f + f / 2),
                    bx, by, bz))
        continue;
      double best = 2;
      for (size_t k = 0; k < boxes.size(); ++k) {
        const Box& x = boxes[k];
        const double lim = x.half + x.grow, h = x.info->height_mm / 1000.0;
        const double d =
            std::max(std::abs(bx - x.at->position[0]), std::abs(by - x.at->position[1])) / lim;
        if (d > 1 || bz < x.at->position[2] - x.grow || bz > x.at->position[2] + h + x.grow)
          continue;
        if (d < best) best = d, label[static_cast<size_t>(v) * W + u] = static_cast<int>(k);
      }
    }
  for (uint32_t v = 0; v < H; ++v)
    for (uint32_t u = 0; u < W; ++u) {
      const int k = label[static_cast<size_t>(v) * W + u];
      if (k < 0) continue;
      Box& x = boxes[k];
      x.u0 = std::min(x.u0, u), x.v0 = std::min(x.v0, v), x.u1 = std::max(x.u1, u),
      x.v1 = std::max(x.v1, v);
      ++x.pixels;
      const bool edge = u == 0 || v == 0 || u + 1 == W || v + 1 == H || label[v * W + u - 1] != k ||
                        label[v * W + u + 1] != k || label[(v - 1) * W + u] != k ||
                        label[(v + 1) * W + u] != k;
      if (!edge) continue;
      const uint8_t ink = is_light(x.info->rgb) ? 20 : 255;
      for (int c = 0; c < 3; ++c) img.pixels[(static_cast<size_t>(v) * W + u) * 3 + c] = ink;
    }
  std::string png;
  if (const std::string why = encode_png(img, png); !why.empty())
    throw std::runtime_error("picture: " + why);
  // Shown max_width wide (a small crop is enlarged); text of about 10 pixels on the page.
  const double shown = std::max<double>(W, max_width), fs = 10.0 * W / shown;
  pic.svg = "<svg class=\"state-picture\" viewBox=\"0 0 " + std::to_string(W) + " " +
            std::to_string(H) + "\" width=\"" + num(shown, 0) + "\" height=\"" +
            num(shown * H / W, 0) + "\" role=\"img\" aria-label=\"" +
            html_escape("frame " + st.frame_name + " of state " + std::to_string(st.index)) + "\">";
  pic.svg += "<image width=\"" + std::to_string(W) + "\" height=\"" + std::to_string(H) +
             "\" href=\"data:image/png;base64," + base64(png) + "\"/>";
  // Each label goes to the first of: just above its box, just below, then farther above or
  // below, where it overlaps no label placed before (its width estimated from its length).
  std::vector<const Box*> found;
  for (const Box& x : boxes) {
    if (x.pixels == 0)
      pic.missing.push_back(x.at->name);
    else
      found.push_back(&x);
  }
  pic.outlined = found.size();
  struct Span {
    double x0, x1, y0, y1;
  };
  std::vector<Span> placed;
  for (const Box* bp : found) {
    const Box& x = *bp;
    const double bw = x.u1 - x.u0 + 1.0, bh = x.v1 - x.v0 + 1.0;
    pic.svg += "<rect x=\"" + num(x.u0) + "\" y=\"" + num(x.v0) + "\" width=\"" + num(bw) +
               "\" height=\"" + num(bh) + "\" fill=\"none\" class=\"p-box\" stroke=\"" +
               piece_colour(s, x.at->name) + "\" stroke-width=\"" + num(1.5 * W / shown, 2) +
               "\"><title>" + html_escape(x.at->name) + "</title></rect>";
    const std::string text = x.at->name + ": " + x.info->colour + ", " +
                             std::to_string(x.info->size_mm) + " x " +
                             std::to_string(x.info->height_mm) + " mm";
    const double tw = 0.56 * fs * static_cast<double>(text.size()), line = 1.15 * fs;
    const double cx = std::clamp(x.u0 + bw / 2, tw / 2, std::max(tw / 2, W - tw / 2));
    double best_y = x.v0 - 0.3 * fs;
    for (int k = 0; k < 12; ++k) {
      const double y =
          k % 2 == 0 ? x.v0 - 0.3 * fs - (k / 2) * line : x.v1 + fs + (k / 2) * line;  // baseline
      const Span sp{cx - tw / 2, cx + tw / 2, y - fs, y + 0.3 * fs};
      if (sp.y0 < 0 || sp.y1 > H) continue;
      bool clear = true;
      for (const Span& o : placed)
        clear = clear && (sp.x1 <= o.x0 || sp.x0 >= o.x1 || sp.y1 <= o.y0 || sp.y0 >= o.y1);
      if (clear) {
        best_y = y;
        break;
      }
    }
    placed.push_back({cx - tw / 2, cx + tw / 2, best_y - fs, best_y + 0.3 * fs});
    pic.svg += "<text x=\"" + num(cx, 1) + "\" y=\"" + num(best_y, 1) + "\" font-size=\"" +
               num(fs, 2) + "\" stroke-width=\"" + num(3 * W / shown, 2) +
               "\" class=\"p-label\" text-anchor=\"middle\">" + html_escape(text) + "</text>";
  }
  pic.svg += "</svg>";
  return pic;
}

}  // namespace onlooker::vision::report
