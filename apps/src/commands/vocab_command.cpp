// `furrow vocab train|convert|info`: train a vocabulary on ORB features of stereo logs or image
// folders (left images), convert between ORB-SLAM text, DBoW2 YAML and furrow binary, and show
// what a vocabulary holds and how a log's features use it. Progress goes to a terminal only.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "commands/commands.hpp"
#include "commands/numeric_options.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/core/progress.hpp"
#include "furrow/core/stopwatch.hpp"
#include "furrow/datasets/dataset.hpp"
#include "furrow/frontend/features.hpp"
#include "furrow/vocab/vocab.hpp"

namespace furrow::apps::cli {
namespace {

// Bounds of the numeric options (numeric_options.hpp): at least one image, threads a machine has.
constexpr double kMaxVocabImages = 1e7;
constexpr double kMaxVocabThreads = 256;

namespace fs = std::filesystem;
using vocab::Descriptors;

/// Turns a gray image into descriptors.
using Extractor = std::function<Descriptors(const cv::Mat& gray)>;

/// furrow's ORB extractor (frontend/, the features the loop detector will look up), or OpenCV's
/// cv::ORB with `opencv` (for vocabularies meant for other systems).
Extractor OrbExtractor(int max_features, const std::string& which) {
  if (which == "opencv") {
    return [max_features](const cv::Mat& gray) {
      cv::Ptr<cv::ORB> orb = cv::ORB::create(max_features);
      std::vector<cv::KeyPoint> keys;
      cv::Mat desc;
      orb->detectAndCompute(gray, cv::noArray(), keys, desc);
      return vocab::DescriptorsFromMat(desc);
    };
  }
  frontend::OrbConfig config;
  config.features = max_features;
  return [config](const cv::Mat& gray) {
    return vocab::DescriptorsFromMat(frontend::ExtractOrb(gray, config).descriptors);
  };
}

// --- inputs: furrow logs / datasets, or plain image folders ------------------------------------

bool IsImage(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".pgm" || ext == ".bmp" ||
         ext == ".tif" || ext == ".tiff";
}

/// The left images of a dataset, or the images of a folder, loadable one at a time.
struct ImageSource {
  std::unique_ptr<datasets::Dataset> dataset;  // or else:
  std::vector<std::string> files;
  std::size_t Size() const { return dataset ? dataset->Size() : files.size(); }
  cv::Mat Load(std::size_t i) const {
    if (dataset) return dataset->Frame(i).left;
    cv::Mat gray = cv::imread(files[i], cv::IMREAD_GRAYSCALE);
    if (gray.empty()) throw InputError(files[i], "", "cannot read image");
    return gray;
  }
};

ImageSource OpenSource(const std::string& path) {
  ImageSource src;
  if (fs::is_regular_file(path) && IsImage(path)) {  // one image (say, the left of a pair)
    src.files.push_back(path);
    return src;
  }
  try {
    src.dataset = datasets::OpenDataset(path);
    return src;
  } catch (const InputError&) {
    if (!fs::is_directory(path)) throw;
    for (const auto& e : fs::directory_iterator(path)) {
      if (e.is_regular_file() && IsImage(e.path())) src.files.push_back(e.path().string());
    }
    if (src.files.empty()) throw;  // neither a dataset nor an image folder: the dataset's reason
    std::sort(src.files.begin(), src.files.end());
    return src;
  }
}

/// Extracts descriptors from images with several threads. Loading is serialised (dataset
/// readers are not promised to be thread-safe), extraction is not; result i is image i's.
class ExtractionJob {
 public:
  ExtractionJob(const std::vector<ImageSource>& sources,
                std::vector<std::pair<std::size_t, std::size_t>> images, const Extractor& extract)
      : sources_(sources), images_(std::move(images)), extract_(extract), out_(images_.size()) {}

  std::vector<Descriptors> Run(int threads) {
    std::vector<std::thread> pool;
    for (int t = 0; t < std::max(1, threads); ++t)
      pool.emplace_back([this] { Work(); });
    for (std::thread& t : pool)
      t.join();
    if (error_) std::rethrow_exception(error_);
    return std::move(out_);
  }

 private:
  void Work() {
    std::size_t i = 0;
    cv::Mat gray;
    while (Next(&i, &gray)) {
      try {
        Descriptors d = extract_(gray);
        const std::lock_guard<std::mutex> lock(mutex_);
        out_[i] = std::move(d);
        progress_.Update(++done_, images_.size());
      } catch (...) {
        Fail();
      }
    }
  }
  bool Next(std::size_t* i, cv::Mat* gray) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (next_ == images_.size() || error_) return false;
    *i = next_++;
    try {
      *gray = sources_[images_[*i].first].Load(images_[*i].second);
    } catch (...) {
      error_ = std::current_exception();
      return false;
    }
    return true;
  }
  void Fail() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = std::current_exception();
  }

  const std::vector<ImageSource>& sources_;
  const std::vector<std::pair<std::size_t, std::size_t>> images_;  // (source, image)
  const Extractor& extract_;
  std::vector<Descriptors> out_;
  std::mutex mutex_;
  std::size_t next_ = 0, done_ = 0;
  std::exception_ptr error_;
  ProgressLine progress_{"extracting ORB features, image", "images"};
};

/// Images taken from each input: max_images shared out as evenly as the inputs allow. Inputs
/// are served smallest first; one with fewer images than its share gives all it has and the
/// rest goes to the others (the largest input takes what division leaves over), so nine equal
/// logs give a ninth each and a single image file its one image.
std::vector<std::size_t> ShareImages(const std::vector<std::size_t>& sizes,
                                     std::size_t max_images) {
  std::vector<std::size_t> order(sizes.size()), take(sizes.size(), 0);
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return sizes[a] < sizes[b]; });
  std::size_t remaining = max_images;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t inputs_left = order.size() - k;
    const std::size_t share = inputs_left == 1 ? remaining : remaining / inputs_left;
    take[order[k]] = std::min(sizes[order[k]], share);
    remaining -= take[order[k]];
  }
  return take;
}

/// Descriptors of up to max_images images shared over the inputs (ShareImages), evenly spaced
/// within each input, in input order. Prints what each input gave when `report` is set.
std::vector<Descriptors> Extract(const std::vector<std::string>& paths, std::size_t max_images,
                                 const Extractor& extract, int threads, bool report) {
  std::vector<ImageSource> sources;
  std::vector<std::size_t> sizes;
  for (const std::string& p : paths) {
    sources.push_back(OpenSource(p));
    sizes.push_back(sources.back().Size());
  }
  const std::vector<std::size_t> take = ShareImages(sizes, max_images);
  std::vector<std::pair<std::size_t, std::size_t>> picked;
  for (std::size_t s = 0; s < sources.size(); ++s) {
    for (std::size_t j = 0; j < take[s]; ++j)
      picked.emplace_back(s, j * sizes[s] / take[s]);
    if (report)
      std::printf("input        %s: %zu of %zu images\n", paths[s].c_str(), take[s], sizes[s]);
  }
  return ExtractionJob(sources, std::move(picked), extract).Run(threads);
}

// --- train --------------------------------------------------------------------------------------

struct TrainArgs {
  std::vector<std::string> inputs;
  std::string output;
  vocab::TrainingOptions training;
  std::string weighting = vocab::ToString(training.weighting);
  std::string scoring = vocab::ToString(training.scoring);
  std::string seeding = NameOf(vocab::kSeedingNames, training.seeding);
  std::size_t max_images = 500;
  int max_features = 2000;
  std::string extractor = "furrow";
  std::uint64_t seed = 1;
};

/// vocab::Train with the level reached on the progress line.
vocab::Vocabulary TrainShowingLevels(const std::vector<Descriptors>& images,
                                     const vocab::TrainingOptions& options, std::uint64_t seed) {
  ProgressLine progress;
  std::mt19937_64 rng(seed);
  return vocab::Train(images, options, rng, [&](int done, int total) {
    progress.Show("training: level " + std::to_string(done) + "/" + std::to_string(total) +
                  " done");
  });
}

int RunTrain(TrainArgs a) {
  a.training.weighting = ParseName("--weighting", "weighting", vocab::kWeightingNames, a.weighting);
  a.training.scoring = ParseName("--scoring", "scoring", vocab::kScoringNames, a.scoring);
  a.training.seeding = ParseName("--seeding", "seeding", vocab::kSeedingNames, a.seeding);
  const vocab::VocabFormat format = vocab::FormatFromPath(a.output);
  const int threads = a.training.threads > 0
                          ? a.training.threads
                          : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  const Stopwatch extraction;
  const std::vector<Descriptors> images =
      Extract(a.inputs, a.max_images, OrbExtractor(a.max_features, a.extractor), threads, true);
  std::size_t features = 0;
  for (const Descriptors& d : images)
    features += d.size();
  std::printf("features     %zu ORB descriptors from %zu images (%.1f s)\n", features,
              images.size(), extraction.ElapsedS());
  const Stopwatch training;
  const vocab::Vocabulary voc = TrainShowingLevels(images, a.training, a.seed);
  vocab::WriteVocabulary(voc, a.output, format);
  std::printf("vocabulary   k %d, L %d, %zu words, %s, %s (trained in %.1f s)\n", voc.params().k,
              voc.params().L, voc.WordCount(), vocab::ToString(voc.params().weighting).c_str(),
              vocab::ToString(voc.params().scoring).c_str(), training.ElapsedS());
  std::printf("written      %s  checksum %s\n", a.output.c_str(),
              vocab::ChecksumHex(vocab::VocabularyChecksum(voc)).c_str());
  return 0;
}

// --- convert ------------------------------------------------------------------------------------

struct ConvertArgs {
  std::string input, output, from, to;
};

/// The format named by `option` (--from, --format), else the one of the path's extension.
vocab::VocabFormat FormatOf(const std::string& path, const std::string& option,
                            const std::string& name) {
  if (name.empty()) return vocab::FormatFromPath(path);
  return ParseName(option, "vocabulary format", vocab::kVocabFormatNames, name);
}

int RunConvert(const ConvertArgs& a) {
  const vocab::VocabFormat from = FormatOf(a.input, "--from", a.from);
  const vocab::VocabFormat to = FormatOf(a.output, "--format", a.to);
  const Stopwatch reading;
  const vocab::Vocabulary voc = vocab::ReadVocabulary(a.input, from);
  const double read_s = reading.ElapsedS();
  const Stopwatch writing;
  vocab::WriteVocabulary(voc, a.output, to);
  std::printf("read %s (%zu words) in %.2f s; wrote %s in %.2f s; checksum %s\n", a.input.c_str(),
              voc.WordCount(), read_s, a.output.c_str(), writing.ElapsedS(),
              vocab::ChecksumHex(vocab::VocabularyChecksum(voc)).c_str());
  return 0;
}

// --- info ---------------------------------------------------------------------------------------

struct InfoArgs {
  std::string vocabulary, log, from;
  std::size_t max_images = 200;
  int max_features = 2000;
  std::string extractor = "furrow";
};

void PrintStructure(const vocab::Vocabulary& voc) {
  const vocab::VocabularyParams& p = voc.params();
  const vocab::VocabularySummary s = vocab::Summarize(voc);
  std::printf(
      "k            %d\nL            %d\nnodes        %zu\nwords        %zu (full tree %.0f)\n",
      p.k, p.L, voc.NodeCount(), voc.WordCount(), std::pow(p.k, p.L));
  std::printf("weighting    %s\nscoring      %s\nchecksum     %s\nword depths ",
              vocab::ToString(p.weighting).c_str(), vocab::ToString(p.scoring).c_str(),
              vocab::ChecksumHex(vocab::VocabularyChecksum(voc)).c_str());
  for (const auto& [depth, count] : s.words_by_depth)
    std::printf(" %d:%zu", depth, count);
  std::printf("\nword weights min %.3f  median %.3f  max %.3f  (%zu stopped, weight 0)\n",
              s.weight_min, s.weight_median, s.weight_max, s.stopped_words);
}

void PrintUsage(const vocab::Vocabulary& voc, const InfoArgs& a) {
  const int threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  const vocab::WordUsage u = vocab::ComputeWordUsage(
      voc,
      Extract({a.log}, a.max_images, OrbExtractor(a.max_features, a.extractor), threads, false));
  const double n = static_cast<double>(std::max<std::size_t>(1, u.images));
  std::printf("log          %s: %zu images, %.0f features/image\n", a.log.c_str(), u.images,
              static_cast<double>(u.features) / n);
  std::printf("words used   %zu of %zu (%.1f%%); %.0f distinct words/image\n", u.words_used,
              voc.WordCount(),
              100.0 * static_cast<double>(u.words_used) / static_cast<double>(voc.WordCount()),
              u.words_per_image);
  std::printf("features     %.1f%% in stopped words; %.1f%% in the 10 most used words\n",
              100.0 * u.stopped_fraction, 100.0 * u.top10_fraction);
  std::printf("mean score   %.4f next image, %.4f image half the log away (%.0f shared words)\n",
              u.score_next, u.score_far, u.shared_words_far);
}

int RunInfo(const InfoArgs& a) {
  const vocab::Vocabulary voc =
      vocab::ReadVocabulary(a.vocabulary, FormatOf(a.vocabulary, "--from", a.from));
  std::printf("file         %s (%.1f MB)\n", a.vocabulary.c_str(),
              static_cast<double>(fs::file_size(a.vocabulary)) / 1e6);
  PrintStructure(voc);
  if (!a.log.empty()) PrintUsage(voc, a);
  return 0;
}

void AddTrain(CLI::App* sub, const std::shared_ptr<TrainArgs>& train,
              const std::shared_ptr<std::string>& which) {
  CLI::App* t = sub->add_subcommand(
      "train", "Train a vocabulary on the ORB features of logs or image folders");
  t->add_option("INPUT", train->inputs,
                "furrow logs, KITTI/EuRoC folders, bags, image folders or image files")
      ->required();
  t->add_option("-o,--output", train->output, "Vocabulary to write (.fvoc binary; .txt, .yml also)")
      ->required();
  t->add_option("-k", train->training.k, "Branching factor")
      ->check(CLI::Range(2, 20))
      ->capture_default_str();
  t->add_option("-L", train->training.L, "Depth (levels below the root)")
      ->check(CLI::Range(1, 10))
      ->capture_default_str();
  t->add_option("--weighting", train->weighting,
                "Word weights: " + Alternatives(vocab::kWeightingNames))
      ->capture_default_str();
  t->add_option("--scoring", train->scoring, "Scoring: " + Alternatives(vocab::kScoringNames))
      ->capture_default_str();
  t->add_option("--max-images", train->max_images,
                "Images used, shared evenly over the inputs (a small input gives all it has)")
      ->check(FiniteIn(1, kMaxVocabImages))
      ->capture_default_str();
  t->add_option("--max-features", train->max_features, "ORB features per image")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  t->add_option("--extractor", train->extractor,
                "ORB extractor: furrow (the frontend's, what the loop detector sees) or opencv")
      ->check(CLI::IsMember({"furrow", "opencv"}))
      ->capture_default_str();
  t->add_option("--seed", train->seed, "Random seed (same seed and input, same vocabulary)")
      ->capture_default_str();
  t->add_option("--threads", train->training.threads,
                "Worker threads (0: all cores); never changes the result")
      ->check(FiniteIn(0, kMaxVocabThreads))
      ->capture_default_str();
  t->add_option("--seeding", train->seeding, "k-means seeding: kmeans++ (D^2) or dbow2 (D)")
      ->capture_default_str();
  t->callback([which] { *which = "train"; });
}

void AddConvert(CLI::App* sub, const std::shared_ptr<ConvertArgs>& convert,
                const std::shared_ptr<std::string>& which) {
  CLI::App* c =
      sub->add_subcommand("convert", "Convert between ORB-SLAM text, DBoW2 YAML and furrow binary");
  c->add_option("INPUT", convert->input, "Vocabulary to read (.txt, .yml, .yml.gz, .fvoc)")
      ->required();
  c->add_option("OUTPUT", convert->output, "Vocabulary to write")->required();
  c->add_option(
      "--from", convert->from,
      "Input format, " + Alternatives(vocab::kVocabFormatNames) + "; default: by extension");
  c->add_option(
      "--format", convert->to,
      "Output format, " + Alternatives(vocab::kVocabFormatNames) + "; default: by extension");
  c->callback([which] { *which = "convert"; });
}

void AddInfo(CLI::App* sub, const std::shared_ptr<InfoArgs>& info,
             const std::shared_ptr<std::string>& which) {
  CLI::App* i =
      sub->add_subcommand("info", "Show a vocabulary; with --log, how a log's features use it");
  i->add_option("VOCABULARY", info->vocabulary, "Vocabulary file")->required();
  i->add_option(
      "--from", info->from,
      "Its format, " + Alternatives(vocab::kVocabFormatNames) + "; default: by extension");
  i->add_option("--log", info->log, "A log or image folder to compute word-usage statistics on");
  i->add_option("--max-images", info->max_images, "Images of --log used")
      ->check(FiniteIn(1, kMaxVocabImages))
      ->capture_default_str();
  i->add_option("--max-features", info->max_features, "ORB features per image")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  i->add_option("--extractor", info->extractor, "ORB extractor: furrow or opencv")
      ->check(CLI::IsMember({"furrow", "opencv"}))
      ->capture_default_str();
  i->callback([which] { *which = "info"; });
}

}  // namespace

Runner AddVocabCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("vocab", "Bag-of-words vocabulary: train, convert, info");
  sub->require_subcommand(1);
  auto which = std::make_shared<std::string>();
  auto train = std::make_shared<TrainArgs>();
  auto convert = std::make_shared<ConvertArgs>();
  auto info = std::make_shared<InfoArgs>();
  AddTrain(sub, train, which);
  AddConvert(sub, convert, which);
  AddInfo(sub, info, which);
  return [which, train, convert, info]() {
    if (*which == "train") return RunTrain(*train);
    if (*which == "convert") return RunConvert(*convert);
    return RunInfo(*info);
  };
}

}  // namespace furrow::apps::cli
