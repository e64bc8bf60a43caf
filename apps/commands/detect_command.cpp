// `dronebee detect`: a fruit detector on a folder of photos, the boxes written as COCO results
// and, given the photos' COCO ground truth, scored with COCO's box AP
// (experiments/perception/coco_evaluation.hpp), the figure the detector is judged by on real
// images.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/command_registry.hpp"
#include "apps/option_checks.hpp"
#include "experiments/perception/coco_evaluation.hpp"
#include "experiments/perception/coco_json.hpp"
#include "experiments/perception/image_files.hpp"
#include "perception/detector_factory.hpp"
#include "runtime/detector_model.hpp"

namespace dronebee::apps {
namespace {

namespace fs = std::filesystem;
using experiments::CocoBox;
using experiments::CocoResult;

/// The confidence floor with --coco: low, since AP rewards every box ranked above the misses and
/// COCO keeps only the best 100 of an image anyway.
constexpr double kApThreshold = 0.05;

struct DetectOptions {
  std::string images;
  std::string coco;
  std::string model = "ffd";
  int size = 0;
  const CLI::Option* size_given = nullptr;
  double threshold = -1;
  const CLI::Option* threshold_given = nullptr;
  std::string out;
  std::string show;
  bool quiet = false;
};

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : ", ") + w;
  return s;
}

bool knows(const std::string& name) {
  const std::vector<std::string> names = perception::detectorNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

/// --model: a detector's name, or a TorchScript file meaning the learned detector with it.
perception::DetectorChoice chooseDetector(const DetectOptions& o) {
  perception::DetectorChoice choice;
  const std::string& m = o.model;
  if (m == "ffd" || knows(m)) {
    choice.name = m;
  } else if (fs::path(m).extension() == ".pt") {
    std::error_code ec;
    if (!fs::is_regular_file(m, ec)) throw CliError("--model " + m + ": no such file");
    choice.name = "ffd";
    choice.model = m;
  } else {
    throw CliError("--model '" + m + "': neither a detector of this build (" + joined(perception::detectorNames()) +
                   ") nor a TorchScript model file (.pt)");
  }
  if (choice.name == "ffd" && !knows("ffd")) {
    throw CliError("--model " + m + ": the learned detector (ffd) is not in this build; detectors here: " +
                   joined(perception::detectorNames()) + " (--model color runs the colour detector)");
  }
  if (choice.name == "ffd" && choice.model.empty()) {
    try {
      choice = runtime::resolveDetectorModel(choice);  // the committed model, found as data files are
    } catch (const std::runtime_error& e) {
      throw CliError(std::string("--model ffd: ") + e.what());
    }
  }
  if (*o.size_given) {
    if (choice.name != "ffd") throw CliError("--size: the " + choice.name + " detector takes no input size (ffd does)");
    choice.input_size = o.size;
  }
  if (*o.threshold_given) {
    choice.min_confidence = o.threshold;
  } else if (!o.coco.empty()) {
    choice.min_confidence = kApThreshold;
  }
  return choice;
}

std::string listed(const std::vector<std::string>& names, std::size_t at_most = 5) {
  std::vector<std::string> first(names.begin(), names.begin() + static_cast<long>(std::min(at_most, names.size())));
  std::string s = joined(first);
  if (names.size() > at_most) s += ", ... (" + std::to_string(names.size() - at_most) + " more)";
  return s;
}

/// The photos to run, each with the image id its results carry.
struct Work {
  std::vector<std::string> paths;
  std::vector<std::int64_t> ids;
  std::vector<const experiments::CocoImage*> gt_images;  // with --coco
};

/// Without ground truth, ids 1..n in file-name order (a file that cannot be read keeps its id, so
/// ids do not move when one fails). With it, each photo takes the id of the ground-truth image
/// of its file name (COCO's file_name may hold a folder: its last part counts); photos it does
/// not list are skipped, and its images missing here stay in the scoring as images where
/// nothing was found, as any COCO scorer treats them on the written file.
Work planWork(const experiments::ImageFolder& folder, const experiments::CocoGroundTruth* gt,
              const std::string& gt_path) {
  Work w;
  if (!gt) {
    w.paths = folder.images;
    for (std::size_t i = 0; i < w.paths.size(); ++i) w.ids.push_back(static_cast<std::int64_t>(i + 1));
    return w;
  }
  std::map<std::string, const experiments::CocoImage*> by_name;
  for (const experiments::CocoImage& im : gt->images) {
    const std::string name = fs::path(im.file_name).filename().string();
    if (name.empty()) throw CliError(gt_path + ": image " + std::to_string(im.id) + " has no file_name");
    if (!by_name.emplace(name, &im).second) throw CliError(gt_path + ": two images are named " + name);
  }
  std::vector<std::string> not_in_gt;
  std::set<std::string> seen;
  for (const std::string& p : folder.images) {
    const std::string name = fs::path(p).filename().string();
    const auto it = by_name.find(name);
    if (it == by_name.end()) {
      not_in_gt.push_back(name);
      continue;
    }
    seen.insert(name);
    w.paths.push_back(p);
    w.ids.push_back(it->second->id);
    w.gt_images.push_back(it->second);
  }
  std::vector<std::string> missing;
  for (const auto& [name, im] : by_name)
    if (!seen.count(name)) missing.push_back(name);
  if (!not_in_gt.empty()) {
    std::cerr << "detect: " << not_in_gt.size() << " image(s) in the folder are not in " << gt_path
              << ", skipped: " << listed(not_in_gt) << "\n";
  }
  if (!missing.empty()) {
    std::cerr << "detect: " << missing.size() << " of the " << gt->images.size() << " images in " << gt_path
              << " are not in the folder; scored as images where nothing was found: " << listed(missing) << "\n";
  }
  return w;
}

std::string figure(double v) {
  if (v < 0) return "-1";  // COCO's "undefined": no ground truth in that range
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << v;
  return s.str();
}

int runDetect(const DetectOptions& o) {
  const perception::DetectorChoice choice = chooseDetector(o);
  std::optional<experiments::CocoGroundTruth> gt;
  if (!o.coco.empty()) {
    try {
      gt = experiments::readCocoGroundTruth(o.coco);
    } catch (const std::runtime_error& e) {
      throw CliError(std::string("--coco: ") + e.what());
    }
  }
  if (!o.show.empty()) {
    std::error_code ec;
    fs::create_directories(o.show, ec);
    if (ec) throw CliError("--show " + o.show + ": cannot make the folder: " + ec.message());
    if (fs::equivalent(o.show, o.images, ec))
      throw CliError("--show: the images' own folder; the drawn copies would overwrite them");
  }
  experiments::ImageFolder folder;
  try {
    folder = experiments::listImageFiles(o.images);
  } catch (const std::runtime_error& e) {
    throw CliError(std::string("--images: ") + e.what());
  }
  if (folder.images.empty()) throw CliError("--images " + o.images + ": no .jpg, .jpeg or .png files");
  const Work work = planWork(folder, gt ? &*gt : nullptr, o.coco);
  if (work.paths.empty()) throw CliError("--images " + o.images + ": none of its images is in " + o.coco);

  std::unique_ptr<services::FruitDetector> detector;
  try {
    detector = perception::makeFruitDetector(choice);
  } catch (const std::exception& e) {
    throw CliError(std::string("--model ") + o.model + ": " + e.what());
  }
  std::cout << "detect: " << detector->name() << (choice.model.empty() ? "" : " (" + choice.model + ")") << " on "
            << work.paths.size() << " images of " << o.images;
  if (choice.min_confidence >= 0) std::cout << ", confidence >= " << choice.min_confidence;
  if (folder.other_files > 0) std::cout << " (" << folder.other_files << " other file(s) there left out)";
  std::cout << "\n" << std::flush;

  // Boxes of the ground truth by image, to draw them with --show.
  std::map<std::int64_t, std::vector<CocoBox>> truth;
  if (gt && !o.show.empty())
    for (const experiments::CocoAnnotation& a : gt->annotations) truth[a.image_id].push_back(a.bbox);

  std::vector<CocoResult> results;
  std::vector<std::string> failed;
  bool progress_shown = false;
  const auto say = [&](const std::string& line) {  // a line of its own, after the progress line
    std::cerr << (progress_shown ? "\n" : "") << line << "\n";
    progress_shown = false;
  };
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = work.paths.size();
  const std::size_t report_every = std::max<std::size_t>(1, n / 100);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& path = work.paths[i];
    const std::string name = fs::path(path).filename().string();
    try {
      const services::Image rgb = experiments::readRgbImage(path);
      if (!work.gt_images.empty()) {
        const experiments::CocoImage& g = *work.gt_images[i];
        if ((g.width > 0 && g.width != rgb.width) || (g.height > 0 && g.height != rgb.height))
          say("detect: " + name + ": warning: " + std::to_string(rgb.width) + "x" + std::to_string(rgb.height) +
              " here, " + std::to_string(g.width) + "x" + std::to_string(g.height) + " in " + o.coco +
              "; its boxes are in this file's pixels");
      }
      const std::vector<services::FruitDetection> found = detector->detect(rgb);
      for (const services::FruitDetection& d : found) {
        CocoResult r;
        r.image_id = work.ids[i];
        r.category_id = 1;
        // Inclusive pixel bounds to COCO's corner and extent: pixels 0..9 are [0, 10).
        r.bbox = {static_cast<double>(d.x_min), static_cast<double>(d.y_min), static_cast<double>(d.width()),
                  static_cast<double>(d.height())};
        r.score = d.confidence;
        r.file_name = name;
        results.push_back(std::move(r));
      }
      if (!o.show.empty()) {
        const auto t = truth.find(work.ids[i]);
        experiments::writeDetectionsImage((fs::path(o.show) / name).string(), rgb, found,
                                          t == truth.end() ? std::vector<CocoBox>{} : t->second);
      }
    } catch (const std::exception& e) {
      failed.push_back(name);
      say("detect: " + path + ": " + e.what() + "; skipped");
    }
    if (!o.quiet && (i % report_every == 0 || i + 1 == n)) {
      std::cerr << "\rdetect: " << (i + 1) << " / " << n << " images (" << (100 * (i + 1) / n) << " %), "
                << results.size() << " apples" << std::flush;
      progress_shown = true;
    }
  }
  if (progress_shown) std::cerr << "\n";
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  writeFileAtomically(o.out, experiments::cocoResultsJson(results));
  std::cout << "detect: " << results.size() << " apples in " << (n - failed.size()) << " images written to " << o.out
            << " (" << std::fixed << std::setprecision(1) << 1000.0 * seconds / static_cast<double>(n)
            << " ms an image)\n";
  if (!failed.empty()) std::cout << "detect: " << failed.size() << " file(s) not read: " << listed(failed, 10) << "\n";
  if (gt) {
    const experiments::CocoBoxAp ap = experiments::evaluateCocoBoxes(*gt, results);
    std::size_t boxes = 0;
    for (const experiments::CocoAnnotation& a : gt->annotations) boxes += !a.iscrowd;
    std::cout << "COCO box AP against " << o.coco << " (" << gt->images.size() << " images, " << boxes
              << " boxes): AP=" << figure(ap.ap) << " AP50=" << figure(ap.ap50) << " AP75=" << figure(ap.ap75)
              << " AP_S=" << figure(ap.ap_small) << " AP_M=" << figure(ap.ap_medium) << " AP_L=" << figure(ap.ap_large)
              << "\n";
  }
  if (!o.show.empty()) std::cout << "detect: drawn images in " << o.show << "\n";
  return failed.empty() ? kExitSuccess : kExitFailure;
}

CommandRun defineDetect(CLI::App& app) {
  auto o = std::make_shared<DetectOptions>();
  app.add_option("--images", o->images, "the folder of photos (.jpg, .jpeg, .png; any size)")
      ->required()
      ->check(checks::inputFolder());
  app.add_option("--coco", o->coco,
                 "COCO instances of these photos (matched by file name): score the boxes with COCO's box AP; "
                 "photos it does not list are skipped, its images missing from the folder count as found empty")
      ->check(checks::inputFile());
  app.add_option("--model", o->model,
                 "the detector: a name (" + joined(perception::detectorNames()) +
                     (knows("ffd") ? "" : "; ffd when built with it") +
                     "), or a TorchScript file (.pt) for the learned detector (ffd) with those weights");
  o->size_given = app.add_option("--size", o->size, "ffd: the input's longer side in pixels (default: the model's)")
                      ->default_str("")
                      ->check(checks::wholeNumber(32, 4096));
  o->threshold_given = app.add_option("--threshold", o->threshold,
                                      "boxes below this confidence are dropped (default: 0.05 with --coco, for AP; "
                                      "else the detector's own)")
                           ->default_str("")
                           ->check(checks::fraction());
  app.add_option("--out", o->out, "the COCO results to write (JSON list of image_id, category_id, bbox, score)")
      ->required()
      ->check(checks::outputFile());
  app.add_option("--show", o->show, "write each photo with its boxes and scores drawn into this folder")
      ->check(checks::outputFolder());
  app.add_flag("--quiet", o->quiet, "no progress line");
  app.footer(
      "Results: one entry a box, bbox [x, y, w, h] in the photo's own pixels, category 1, the file name\n"
      "beside the image id. Image ids come from --coco by file name, else 1..n in file-name order. The\n"
      "file is written whole or not at all. AP is printed as COCO's summary (percent; -1: no box of that\n"
      "size). A file that cannot be read (empty, not an image, cut short) is reported and skipped; the\n"
      "others are still run and scored, and the exit code is 1 (2: a usage error, nothing run).");
  return [o] { return runDetect(*o); };
}

}  // namespace

DRONEBEE_REGISTER_COMMAND(Command{{"detect"},
                                  "a fruit detector on a folder of photos: COCO results, and COCO box AP "
                                  "against their ground truth (--coco)",
                                  &defineDetect});

}  // namespace dronebee::apps
