// `dronebee detect` run as a user would, on a folder made here: synthetic photos of red discs on
// green (whose boxes are known), a file that is no image, a JPEG cut short, a photo the ground
// truth does not list, and a ground-truth image the folder lacks. The binary is the one built
// (DRONEBEE_CLI); its output files are read back with the project's COCO reader.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "experiments/perception/coco_evaluation.hpp"
#include "experiments/perception/coco_json.hpp"
#include "perception/detector_factory.hpp"

namespace dronebee::apps {
namespace {

namespace fs = std::filesystem;
using experiments::CocoBox;
using experiments::CocoResult;

struct Disc {
  int cx, cy, r;
  /// The disc's pixels as COCO's box: cv::circle fills cx - r .. cx + r.
  CocoBox box() const { return {double(cx - r), double(cy - r), double(2 * r + 1), double(2 * r + 1)}; }
};

/// Red apples on a leaf-green background, with a little texture so it is not one flat colour.
cv::Mat photo(const std::vector<Disc>& discs) {
  cv::Mat bgr(240, 320, CV_8UC3, cv::Scalar(50, 140, 60));
  for (int y = 0; y < bgr.rows; y += 16) cv::line(bgr, {0, y}, {bgr.cols - 1, y}, cv::Scalar(40, 120, 50));
  for (const Disc& d : discs) cv::circle(bgr, {d.cx, d.cy}, d.r, cv::Scalar(30, 30, 200), cv::FILLED, cv::LINE_8);
  return bgr;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct CliRun {
  int code = -1;
  std::string out, err;
};

double iou(const CocoBox& a, const CocoBox& b) {
  const double w = std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x);
  const double h = std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y);
  if (w <= 0 || h <= 0) return 0;
  return w * h / (a.w * a.h + b.w * b.h - w * h);
}

class DetectCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string base = (fs::temp_directory_path() / "dronebee-detect-XXXXXX").string();
    ASSERT_NE(::mkdtemp(base.data()), nullptr);
    root_ = base;
    images_ = root_ / "images";
    fs::create_directories(images_);
    cv::imwrite((images_ / "a.png").string(), photo(a_));
    cv::imwrite((images_ / "b.png").string(), photo(b_));
    cv::imwrite((images_ / "c.png").string(), photo({}));            // no apple
    cv::imwrite((images_ / "extra.png").string(), photo(b_));        // not in the ground truth
    std::ofstream(images_ / "broken.png") << "not an image at all";  // in the ground truth
    std::vector<unsigned char> jpeg;
    cv::imencode(".jpg", photo(a_), jpeg);
    std::ofstream(images_ / "cut.jpg", std::ios::binary)
        .write(reinterpret_cast<const char*>(jpeg.data()), static_cast<std::streamsize>(jpeg.size() / 2));
    std::ofstream(images_ / "notes.txt") << "not an image name: left out";

    // Ground truth: a (2 apples), b (1), c (none), broken (1: missed, the file cannot be read),
    // absent.png (1: missed, not in the folder).
    std::ostringstream gt;
    gt << R"({"images": [{"id": 10, "file_name": "a.png", "width": 320, "height": 240},
                         {"id": 20, "file_name": "sub/b.png", "width": 320, "height": 240},
                         {"id": 30, "file_name": "c.png", "width": 320, "height": 240},
                         {"id": 40, "file_name": "broken.png", "width": 320, "height": 240},
                         {"id": 50, "file_name": "absent.png", "width": 320, "height": 240}],
             "annotations": [)";
    int id = 1;
    const auto ann = [&](int image, const Disc& d) {
      const CocoBox b = d.box();
      gt << (id > 1 ? "," : "") << R"({"id": )" << id << R"(, "image_id": )" << image
         << R"(, "category_id": 1, "iscrowd": 0, "area": )" << b.w * b.h << R"(, "bbox": [)" << b.x << ", " << b.y
         << ", " << b.w << ", " << b.h << "]}";
      ++id;
    };
    for (const Disc& d : a_) ann(10, d);
    for (const Disc& d : b_) ann(20, d);
    ann(40, {100, 100, 20});
    ann(50, {100, 100, 20});
    gt << R"(], "categories": [{"id": 1, "name": "apple"}]})";
    gt_ = root_ / "gt.json";
    std::ofstream(gt_) << gt.str();
  }
  void TearDown() override { fs::remove_all(root_); }

  CliRun run(const std::string& args) {
    const fs::path out = root_ / "stdout.txt", err = root_ / "stderr.txt";
    const std::string cmd =
        std::string("'") + DRONEBEE_CLI + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    CliRun r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }

  std::vector<CocoResult> resultsOf(int image_id, const std::vector<CocoResult>& all) {
    std::vector<CocoResult> r;
    for (const CocoResult& x : all)
      if (x.image_id == image_id) r.push_back(x);
    return r;
  }

  /// Whether every disc has a detection on it (IoU > 0.8).
  static bool found(const std::vector<Disc>& discs, const std::vector<CocoResult>& results) {
    for (const Disc& d : discs) {
      bool hit = false;
      for (const CocoResult& r : results) hit = hit || iou(r.bbox, d.box()) > 0.8;
      if (!hit) return false;
    }
    return true;
  }

  fs::path root_, images_, gt_;
  const std::vector<Disc> a_ = {{70, 60, 18}, {210, 150, 34}};
  const std::vector<Disc> b_ = {{160, 120, 25}};
};

TEST_F(DetectCommand, ScoresTheReadableImagesAndReportsTheOthers) {
  const fs::path pred = root_ / "pred.json";
  const CliRun r = run("detect --images '" + images_.string() + "' --coco '" + gt_.string() +
                       "' --model color --out '" + pred.string() + "' --quiet");
  const std::string all = r.out + r.err;
  // Exit 1: a file could not be read; the others were still run, written and scored.
  EXPECT_EQ(r.code, 1) << all;
  EXPECT_NE(r.err.find("broken.png: not an image; skipped"), std::string::npos) << r.err;
  // cut.jpg and extra.png are not in the ground truth: skipped, not even read.
  EXPECT_NE(r.err.find("2 image(s) in the folder are not in " + gt_.string() + ", skipped: cut.jpg, extra.png"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("1 of the 5 images in " + gt_.string() + " are not in the folder"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("absent.png"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("1 other file(s) there left out"), std::string::npos) << r.out;  // notes.txt

  // The file is a valid COCO results list, ids from the ground truth (b.png's entry is
  // sub/b.png: matched by its last part).
  const std::vector<CocoResult> results = experiments::readCocoResults(pred.string());
  for (const CocoResult& x : results) {
    EXPECT_TRUE(x.image_id == 10 || x.image_id == 20) << x.image_id << " " << x.file_name;
    EXPECT_EQ(x.category_id, 1);
  }
  EXPECT_TRUE(found(a_, resultsOf(10, results)));
  EXPECT_TRUE(found(b_, resultsOf(20, results)));
  EXPECT_EQ(resultsOf(10, results).front().file_name, "a.png");
  for (const auto& e : fs::directory_iterator(root_))
    EXPECT_EQ(e.path().filename().string().find("pred.json.tmp"), std::string::npos) << "temporary file left";

  // The AP printed is the file's against the whole ground truth, as any COCO scorer gives for
  // these two files: the unreadable and the missing image count as images where nothing was
  // found. The three findable boxes are found, and nothing else: recall 3/5 at precision 1, 61
  // of the 101 recall points (were those two images left out, it would be 100).
  const experiments::CocoBoxAp ap =
      experiments::evaluateCocoBoxes(experiments::readCocoGroundTruth(gt_.string()), results);
  std::ostringstream expected;
  expected << std::fixed << std::setprecision(2) << "AP=" << ap.ap << " AP50=" << ap.ap50;
  EXPECT_NE(r.out.find(expected.str()), std::string::npos) << r.out << "\nexpected " << expected.str();
  EXPECT_NEAR(ap.ap50, 100.0 * 61 / 101, 1e-6);
  EXPECT_NE(r.out.find("(5 images, 5 boxes)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("AP_S=-1 AP_M=60.40 AP_L=-1"), std::string::npos) << r.out;  // -1: no box of that size
}

TEST_F(DetectCommand, WithoutGroundTruthIdsFollowTheFileNames) {
  const fs::path pred = root_ / "pred.json";
  std::ofstream(pred) << "an older file, replaced whole";
  const CliRun r = run("detect --images '" + images_.string() + "' --model color --out '" + pred.string() + "'");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  // Sorted: a.png 1, b.png 2, broken.png 3, c.png 4, cut.jpg 5, extra.png 6.
  const std::vector<CocoResult> results = experiments::readCocoResults(pred.string());
  EXPECT_TRUE(found(a_, resultsOf(1, results)));
  EXPECT_TRUE(found(b_, resultsOf(2, results)));
  EXPECT_TRUE(found(b_, resultsOf(6, results)));
  EXPECT_TRUE(resultsOf(3, results).empty());
  EXPECT_TRUE(resultsOf(5, results).empty());
  EXPECT_NE(r.err.find("broken.png: not an image; skipped"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cut.jpg: JPEG cut short"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("2 file(s) not read: broken.png, cut.jpg"), std::string::npos) << r.out;
  // The progress line, on stderr.
  EXPECT_TRUE(std::regex_search(r.err, std::regex("\rdetect: 6 / 6 images \\(100 %\\), [0-9]+ apples"))) << r.err;
  EXPECT_EQ(r.out.find("COCO box AP"), std::string::npos);
}

TEST_F(DetectCommand, AllReadableIsExitZero) {
  fs::remove(images_ / "broken.png");
  fs::remove(images_ / "cut.jpg");
  const CliRun r = run("detect --images '" + images_.string() + "' --model color --quiet --out '" +
                       (root_ / "p.json").string() + "'");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(r.err, "");
}

TEST_F(DetectCommand, ShowDrawsEveryReadableImage) {
  const fs::path show = root_ / "show";  // made by the command
  const CliRun r = run("detect --images '" + images_.string() + "' --model color --quiet --out '" +
                       (root_ / "p.json").string() + "' --show '" + show.string() + "'");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  for (const char* name : {"a.png", "b.png", "c.png", "extra.png"}) {
    const cv::Mat drawn = cv::imread((show / name).string());
    ASSERT_FALSE(drawn.empty()) << name;
    EXPECT_EQ(drawn.size(), cv::Size(320, 240));
  }
  EXPECT_FALSE(fs::exists(show / "broken.png"));
  EXPECT_FALSE(fs::exists(show / "cut.jpg"));
  // a.png: the detection's box is drawn (yellow: much green) on the disc's red left edge; the
  // photo itself is unchanged.
  const cv::Mat drawn = cv::imread((show / "a.png").string());
  EXPECT_GT(drawn.at<cv::Vec3b>(a_[1].cy, a_[1].cx - a_[1].r)[1], 150) << "no box at the disc's left edge";
  EXPECT_LT(cv::imread((images_ / "a.png").string()).at<cv::Vec3b>(a_[1].cy, a_[1].cx - a_[1].r)[1], 100);
}

TEST_F(DetectCommand, ShowNeverWritesIntoTheImagesFolder) {
  const CliRun r = run("detect --images '" + images_.string() + "' --model color --out '" +
                       (root_ / "p.json").string() + "' --show '" + images_.string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--show: the images' own folder"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(root_ / "p.json"));
}

TEST_F(DetectCommand, AnUnreadableGroundTruthIsAUsageError) {
  std::ofstream(root_ / "bad.json") << R"({"images": [{"id": 1}], "annotations": [{"image_id": 1}]})";
  const CliRun r = run("detect --images '" + images_.string() + "' --coco '" + (root_ / "bad.json").string() +
                       "' --model color --out '" + (root_ / "p.json").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.json: annotations[0]: missing 'category_id'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(root_ / "p.json"));
}

TEST_F(DetectCommand, TheLearnedDetectorByDefaultOrAClearError) {
  const std::vector<std::string> names = perception::detectorNames();
  if (std::find(names.begin(), names.end(), "ffd") != names.end()) GTEST_SKIP() << "this build has ffd";
  const CliRun r = run("detect --images '" + images_.string() + "' --out '" + (root_ / "p.json").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--model ffd: the learned detector (ffd) is not in this build; detectors here: color"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace dronebee::apps
