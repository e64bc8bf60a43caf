#include "experiments/perception/coco_json.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace dronebee::experiments {
namespace {

using nlohmann::json;

/// Errors name the file and the field: "gt.json: annotations[3].bbox: expected 4 numbers".
[[noreturn]] void fail(const std::string& source, const std::string& where, const std::string& what) {
  throw std::runtime_error(source + ": " + (where.empty() ? "" : where + ": ") + what);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

json parse(const std::string& text, const std::string& source) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    fail(source, "", std::string("not JSON (") + e.what() + ")");
  }
}

const json& member(const json& object, const char* key, const std::string& where, const std::string& source) {
  const auto it = object.find(key);
  if (it == object.end()) fail(source, where, std::string("missing '") + key + "'");
  return *it;
}

std::int64_t integer(const json& value, const std::string& where, const std::string& source) {
  if (!value.is_number_integer()) fail(source, where, "expected a whole number, got " + value.dump());
  return value.get<std::int64_t>();
}

double number(const json& value, const std::string& where, const std::string& source) {
  if (!value.is_number()) fail(source, where, "expected a number, got " + value.dump());
  const double v = value.get<double>();
  if (!std::isfinite(v)) fail(source, where, "expected a finite number");
  return v;
}

CocoBox box(const json& value, const std::string& where, const std::string& source) {
  if (!value.is_array() || value.size() != 4) fail(source, where, "expected 4 numbers [x, y, w, h]");
  CocoBox b{number(value[0], where, source), number(value[1], where, source), number(value[2], where, source),
            number(value[3], where, source)};
  if (b.w < 0 || b.h < 0) fail(source, where, "a box with negative width or height");
  return b;
}

const json& array(const json& object, const char* key, const std::string& source) {
  const json& a = member(object, key, "", source);
  if (!a.is_array()) fail(source, key, "expected a list");
  return a;
}

std::string at(const char* list, std::size_t i) {
  return std::string(list) + "[" + std::to_string(i) + "]";
}

}  // namespace

CocoGroundTruth parseCocoGroundTruth(const std::string& text, const std::string& source) {
  const json doc = parse(text, source);
  if (!doc.is_object()) fail(source, "", "expected a COCO instances object {images, annotations, categories}");
  CocoGroundTruth gt;
  std::set<std::int64_t> image_ids;
  const json& images = array(doc, "images", source);
  for (std::size_t i = 0; i < images.size(); ++i) {
    const json& im = images[i];
    const std::string where = at("images", i);
    if (!im.is_object()) fail(source, where, "expected an object");
    CocoImage image;
    image.id = integer(member(im, "id", where, source), where + ".id", source);
    if (!image_ids.insert(image.id).second)
      fail(source, where + ".id", "image id " + std::to_string(image.id) + " twice");
    if (im.contains("file_name")) {
      if (!im["file_name"].is_string()) fail(source, where + ".file_name", "expected a string");
      image.file_name = im["file_name"].get<std::string>();
    }
    if (im.contains("width")) image.width = static_cast<int>(integer(im["width"], where + ".width", source));
    if (im.contains("height")) image.height = static_cast<int>(integer(im["height"], where + ".height", source));
    gt.images.push_back(std::move(image));
  }
  const json& annotations = array(doc, "annotations", source);
  std::set<std::int64_t> used_categories;
  for (std::size_t i = 0; i < annotations.size(); ++i) {
    const json& an = annotations[i];
    const std::string where = at("annotations", i);
    if (!an.is_object()) fail(source, where, "expected an object");
    CocoAnnotation a;
    if (an.contains("id")) a.id = integer(an["id"], where + ".id", source);
    a.image_id = integer(member(an, "image_id", where, source), where + ".image_id", source);
    if (!image_ids.count(a.image_id))
      fail(source, where + ".image_id", "image " + std::to_string(a.image_id) + " is not in 'images'");
    a.category_id = integer(member(an, "category_id", where, source), where + ".category_id", source);
    a.bbox = box(member(an, "bbox", where, source), where + ".bbox", source);
    a.area = an.contains("area") ? number(an["area"], where + ".area", source) : a.bbox.w * a.bbox.h;
    if (an.contains("iscrowd")) {
      const json& c = an["iscrowd"];
      if (c.is_boolean()) {
        a.iscrowd = c.get<bool>();
      } else {
        a.iscrowd = integer(c, where + ".iscrowd", source) != 0;
      }
    }
    used_categories.insert(a.category_id);
    gt.annotations.push_back(a);
  }
  std::set<std::int64_t> categories;
  if (doc.contains("categories")) {
    const json& cats = array(doc, "categories", source);
    for (std::size_t i = 0; i < cats.size(); ++i) {
      const std::string where = at("categories", i);
      if (!cats[i].is_object()) fail(source, where, "expected an object");
      categories.insert(integer(member(cats[i], "id", where, source), where + ".id", source));
    }
  }
  if (categories.empty()) categories = used_categories;
  gt.category_ids.assign(categories.begin(), categories.end());
  return gt;
}

CocoGroundTruth readCocoGroundTruth(const std::string& path) {
  return parseCocoGroundTruth(slurp(path), path);
}

std::vector<CocoResult> parseCocoResults(const std::string& text, const std::string& source) {
  const json doc = parse(text, source);
  if (!doc.is_array()) fail(source, "", "expected a COCO results list [{image_id, category_id, bbox, score}, ...]");
  std::vector<CocoResult> results;
  results.reserve(doc.size());
  for (std::size_t i = 0; i < doc.size(); ++i) {
    const json& r = doc[i];
    const std::string where = "[" + std::to_string(i) + "]";
    if (!r.is_object()) fail(source, where, "expected an object");
    CocoResult res;
    res.image_id = integer(member(r, "image_id", where, source), where + ".image_id", source);
    res.category_id = integer(member(r, "category_id", where, source), where + ".category_id", source);
    res.bbox = box(member(r, "bbox", where, source), where + ".bbox", source);
    res.score = number(member(r, "score", where, source), where + ".score", source);
    if (r.contains("file_name") && r["file_name"].is_string()) res.file_name = r["file_name"].get<std::string>();
    results.push_back(std::move(res));
  }
  return results;
}

std::vector<CocoResult> readCocoResults(const std::string& path) {
  return parseCocoResults(slurp(path), path);
}

std::string cocoResultsJson(const std::vector<CocoResult>& results) {
  // One entry a line: a person can read it, grep it, and diff two runs.
  std::string out = "[";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const CocoResult& r = results[i];
    nlohmann::ordered_json entry = {{"image_id", r.image_id},
                                    {"category_id", r.category_id},
                                    {"bbox", {r.bbox.x, r.bbox.y, r.bbox.w, r.bbox.h}},
                                    {"score", r.score}};
    if (!r.file_name.empty()) entry["file_name"] = r.file_name;
    // A file name that is not UTF-8 is written with U+FFFD where it is not, instead of throwing.
    out += (i == 0 ? "\n" : ",\n") + entry.dump(-1, ' ', false, json::error_handler_t::replace);
  }
  return out + (results.empty() ? "]\n" : "\n]\n");
}

}  // namespace dronebee::experiments
