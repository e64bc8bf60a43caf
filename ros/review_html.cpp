// The self-contained review page: data as JSON in the page, drawn by a small script (SVG).
#include <nlohmann/json.hpp>

#include <sstream>

#include "ros/review.hpp"

namespace dronebee::ros {
namespace {

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string fixed3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

const char* kStyle = R"CSS(
body{font-family:sans-serif;margin:1em;color:#222}
h1{font-size:1.3em} h2{font-size:1.1em;margin-top:1.2em}
#controls{position:sticky;top:0;background:#fff;padding:.4em 0;border-bottom:1px solid #ccc}
#slider{width:70%}
.layout{display:flex;gap:2em;align-items:flex-start}
svg text{font-size:12px;font-family:monospace}
rect.node{stroke:#555;stroke-width:1}
.st-IDLE{fill:#eeeeee} .st-RUNNING{fill:#ffd54f} .st-SUCCESS{fill:#81c784} .st-FAILURE{fill:#e57373} .st-SKIPPED{fill:#b0bec5}
table{border-collapse:collapse;font-size:12px} td,th{border:1px solid #ddd;padding:2px 6px;text-align:left}
tr.FAILURE td{background:#fde0e0}
.plot{margin:.3em 0}
)CSS";

const char* kScript = R"JS(
const D = JSON.parse(document.getElementById('data').textContent);
const NAMES = ['IDLE','RUNNING','SUCCESS','FAILURE','SKIPPED'];
const ROW = 18, INDENT = 18, SVGNS = 'http://www.w3.org/2000/svg';
function el(tag, attrs, parent) {
  const e = document.createElementNS(SVGNS, tag);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  if (parent) parent.appendChild(e);
  return e;
}
const tree = document.getElementById('tree');
tree.setAttribute('height', D.nodes.length * ROW + 10);
tree.setAttribute('width', 520);
const rects = [];
D.nodes.forEach((n, i) => {
  const x = 5 + n.d * INDENT, y = 5 + i * ROW;
  if (n.p >= 0) {
    const px = 5 + D.nodes[n.p].d * INDENT + 6, py = 5 + n.p * ROW + ROW - 4;
    el('path', {d: `M${px},${py} V${y + ROW / 2 - 2} H${x}`, fill: 'none', stroke: '#999'}, tree);
  }
  const r = el('rect', {x: x, y: y, width: 12, height: ROW - 6, rx: 3, 'class': 'node st-IDLE',
                         'data-uid': n.uid, 'data-path': n.path}, tree);
  const t = el('text', {x: x + 16, y: y + ROW - 7}, tree);
  t.textContent = n.label;
  el('title', {}, r).textContent = n.path;
  rects.push(r);
});
function statusAt(t) {
  // A node that completed in the shown tick keeps its result, though its parent reset it.
  const s = new Array(D.nodes.length).fill(0);
  let tick = -1;
  for (const tr of D.transitions) { if (tr[0] > t + 1e-6) break; tick = tr[3]; }
  for (const [ts, k] of D.ticks) { if (ts > t + 1e-6) break; tick = Math.max(tick, k); }
  for (const [ts, n, st, k, prev] of D.transitions) {
    if (ts > t + 1e-6) break;
    if (st === 0 && k === tick && (prev === 2 || prev === 3)) continue;
    s[n] = st;
  }
  return s;
}
function blackboardAt(t) {
  const last = {};
  for (const [ts, k, type, v] of D.blackboard) { if (ts > t + 1e-6) break; last[k] = [type, v, ts]; }
  return last;
}
const plots = [];
D.series.forEach(s => {
  const div = document.createElement('div'); div.className = 'plot';
  document.getElementById('plots').appendChild(div);
  const W = 640, H = 120, L = 50;
  const svg = el('svg', {width: W, height: H + 20, 'class': 'series', 'data-name': s.name}, div);
  let lo = Math.min(...s.pts.map(p => p[1])), hi = Math.max(...s.pts.map(p => p[1]));
  if (hi === lo) { hi += 1; lo -= 1; }
  const X = t => L + (W - L - 10) * (t - D.t0) / Math.max(D.t1 - D.t0, 1e-9);
  const Y = v => 5 + (H - 10) * (hi - v) / (hi - lo);
  el('rect', {x: L, y: 5, width: W - L - 10, height: H - 10, fill: '#fafafa', stroke: '#ccc'}, svg);
  el('polyline', {points: s.pts.map(p => X(p[0]).toFixed(1) + ',' + Y(p[1]).toFixed(1)).join(' '),
                  fill: 'none', stroke: '#1565c0'}, svg);
  el('text', {x: 2, y: 14}, svg).textContent = +hi.toPrecision(4);
  el('text', {x: 2, y: H - 2}, svg).textContent = +lo.toPrecision(4);
  el('text', {x: L, y: H + 15}, svg).textContent = s.name;
  const cursor = el('line', {y1: 5, y2: H - 5, stroke: '#c62828'}, svg);
  plots.push({X: X, cursor: cursor});
});
function update(t) {
  const s = statusAt(t);
  rects.forEach((r, i) => r.setAttribute('class', 'node st-' + NAMES[s[i]]));
  document.getElementById('now').textContent = t.toFixed(3);
  const bb = blackboardAt(t), body = document.getElementById('bb');
  body.innerHTML = '';
  Object.keys(bb).sort().forEach(k => {
    const tr = document.createElement('tr');
    [k, bb[k][0], bb[k][1], bb[k][2].toFixed(3)].forEach(v => {
      const td = document.createElement('td'); td.textContent = v; tr.appendChild(td);
    });
    body.appendChild(tr);
  });
  plots.forEach(p => { p.cursor.setAttribute('x1', p.X(t)); p.cursor.setAttribute('x2', p.X(t)); });
}
const slider = document.getElementById('slider');
slider.min = D.t0; slider.max = D.t1; slider.step = D.step;
let start = D.at;
const m = /t=([0-9.eE+-]+)/.exec(location.hash);
if (m) start = parseFloat(m[1]);
slider.value = start;
slider.addEventListener('input', () => update(parseFloat(slider.value)));
update(start);
)JS";

}  // namespace

std::string reviewHtml(const MissionLog& log, const MissionReview& review, const std::string& title,
                       std::optional<bt::Nanoseconds> at) {
  using nlohmann::json;
  const TreeDescription& tree = log.tree;
  json d;
  d["t0"] = bt::toSeconds(log.start);
  d["t1"] = bt::toSeconds(log.end);
  d["at"] = bt::toSeconds(at.value_or(log.end));
  d["step"] = 0.001;
  json nodes = json::array();
  for (const TreeNodeInfo& n : tree.nodes)
    nodes.push_back({{"uid", n.uid},
                     {"label", n.name == n.id ? n.id : n.name + " (" + n.id + ")"},
                     {"d", n.depth},
                     {"p", n.parent},
                     {"path", n.path},
                     {"kind", n.kind}});
  d["nodes"] = nodes;
  json trs = json::array();
  for (const LoggedTransition& t : log.transitions) {
    const int i = tree.indexOfUid(t.uid);
    if (i >= 0)
      trs.push_back({bt::toSeconds(t.stamp), i, static_cast<int>(t.current), t.tick, static_cast<int>(t.previous)});
  }
  d["transitions"] = trs;
  json ticks = json::array();
  for (const LoggedTick& t : log.ticks) ticks.push_back({bt::toSeconds(t.stamp), t.tick});
  d["ticks"] = ticks;
  json bb = json::array();
  for (const LoggedBlackboardWrite& w : log.blackboard) bb.push_back({bt::toSeconds(w.stamp), w.key, w.type, w.value});
  d["blackboard"] = bb;
  json series = json::array();
  for (const Series& s : log.series) {
    json pts = json::array();
    const std::size_t stride = std::max<std::size_t>(1, s.points.size() / 2000);  // at most ~2000 points a plot
    for (std::size_t i = 0; i < s.points.size(); i += stride) pts.push_back({s.points[i].first, s.points[i].second});
    series.push_back({{"name", s.name}, {"pts", pts}});
  }
  d["series"] = series;
  std::string data = d.dump();
  for (std::size_t p = 0; (p = data.find("</", p)) != std::string::npos; p += 3) data.replace(p, 2, "<\\/");

  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << escape(title) << "</title><style>" << kStyle
    << "</style></head><body>\n<h1>Mission review: " << escape(title) << "</h1>\n<p id=\"summary\">tree <b>"
    << escape(tree.main_tree_id) << "</b> (" << tree.nodes.size() << " nodes, hash " << escape(log.tree_hash)
    << "), result <b id=\"result\">" << bt::toString(review.result) << "</b> after " << review.ticks << " ticks, "
    << fixed3(bt::toSeconds(review.end - review.start)) << " s; " << review.failures.size() << " failures</p>\n"
    << "<div id=\"controls\">t = <span id=\"now\"></span> s <input type=\"range\" id=\"slider\"></div>\n"
    << "<div class=\"layout\"><div><h2>Tree</h2><svg id=\"tree\"></svg></div>"
    << "<div><h2>Blackboard</h2><table><thead><tr><th>key</th><th>type</th><th>value</th><th>written (s)</th></tr>"
    << "</thead><tbody id=\"bb\"></tbody></table></div></div>\n<h2>Plots</h2><div id=\"plots\"></div>\n"
    << "<h2>Failures</h2><table id=\"failures\"><tr><th>t (s)</th><th>tick</th><th>node</th><th>cause</th></tr>";
  for (const FailureReport& f : review.failures) {
    const TreeNodeInfo& n = tree.nodes[static_cast<std::size_t>(f.node)];
    h << "<tr class=\"FAILURE\"><td>" << fixed3(bt::toSeconds(f.stamp)) << "</td><td>" << f.tick << "</td><td>"
      << escape(n.path) << "</td><td>"
      << (f.cause ? escape(f.cause->service + "(" + f.cause->request + ") -> " + f.cause->response) : "")
      << "</td></tr>";
  }
  h << "</table>\n<h2>Timeline</h2><table "
       "id=\"timeline\"><tr><th>start</th><th>end</th><th>result</th><th>node</th></tr>";
  for (const NodeRun& r : review.timeline) {
    const TreeNodeInfo& n = tree.nodes[static_cast<std::size_t>(r.node)];
    const std::string res = r.result == bt::NodeStatus::IDLE ? "HALTED" : std::string(bt::toString(r.result));
    h << "<tr class=\"" << res << "\"><td>" << fixed3(bt::toSeconds(r.start)) << "</td><td>"
      << fixed3(bt::toSeconds(r.end)) << "</td><td>" << res << "</td><td>" << escape(n.path) << "</td></tr>";
  }
  h << "</table>\n<script type=\"application/json\" id=\"data\">" << data << "</script>\n<script>" << kScript
    << "</script>\n</body></html>\n";
  return h.str();
}

}  // namespace dronebee::ros
