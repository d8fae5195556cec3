// furrow_vocab_bench: figures on synthetic data, one core.
//   - a full k = 10 tree of depth 5 (10^5 words) and 6 (10^6 words), node descriptors made by
//     perturbing the parent's, so descriptors descend the way they do in a trained tree;
//   - images of 2000 descriptors drawn three ways: uniform over the words, simulator-like, and
//     skewed towards popular subtrees;
//   - load time of the text and binary files, transform time per image, query time at
//     database sizes 100, 1000, 10000; training time on 1 and all threads.
// Usage: furrow_vocab_bench [--quick]   (--quick: 10^5 words only, database up to 1000)
// Query cost is proportional to the postings visited (entries x words shared with the query),
// so it is printed with the figures.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <random>
#include <string>
#include <thread>

#include "furrow/core/stopwatch.hpp"
#include "furrow/vocab/vocab.hpp"

namespace {

using namespace furrow::vocab;
/// Thread CPU time: the figures are per core and hold on a machine shared with other work
/// (wall time would count the time other processes had the core).
struct Clock {
  using time_point = double;
  static double now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
  }
};

double MsSince(double t0) {
  return Clock::now() - t0;
}

Descriptor Perturb(Descriptor d, int flips, std::mt19937_64& rng) {
  for (int i = 0; i < flips; ++i) {
    const std::uint64_t bit = rng() % 256;
    d[bit / 64] ^= std::uint64_t{1} << (bit % 64);
  }
  return d;
}

/// Full tree, k children per inner node, depth L, nodes in breadth-first order.
Vocabulary SyntheticTree(int k, int L, std::mt19937_64& rng) {
  VocabularyNodes t;
  t.params = {k, L, Weighting::kTfIdf, Scoring::kL1};
  t.parent.push_back(0);
  t.descriptor.push_back(Descriptor{});
  std::size_t level_begin = 0, level_end = 1;
  for (int depth = 1; depth <= L; ++depth) {
    const int flips = std::max(6, 48 >> (depth - 1));
    for (std::size_t p = level_begin; p < level_end; ++p) {
      for (int c = 0; c < k; ++c) {
        t.parent.push_back(static_cast<NodeId>(p));
        t.descriptor.push_back(depth == 1 ? Descriptor{rng(), rng(), rng(), rng()}
                                          : Perturb(t.descriptor[p], flips, rng));
      }
    }
    level_begin = level_end;
    level_end = t.parent.size();
  }
  t.weight.resize(t.parent.size());
  for (double& w : t.weight)
    w = 0.5 + 7.5 * static_cast<double>(rng() % 1000) / 1000.0;
  return Vocabulary(std::move(t));
}

/// How images pick words. Each feature descends the full tree choosing child c with probability
/// ~ exp(-c / spread) (c = 0..k-1), then perturbs that leaf by 6 bits. spread 2.5 makes popular
/// subtrees (unrelated images share ~20% of their words, a pessimistic case), spread 5 shares
/// about as many words as simulator images do (~100 of ~1850); 1e9 is uniform.
struct ImageModel {
  const char* name;
  double spread;
};

Descriptors SyntheticImage(const Vocabulary& voc, const ImageModel& model, std::mt19937_64& rng) {
  const VocabularyNodes& t = voc.nodes();
  const auto k = static_cast<std::size_t>(t.params.k);
  Descriptors image;
  for (int f = 0; f < 2000; ++f) {
    std::size_t node = 0;
    for (int d = 0; d < t.params.L; ++d) {
      const double u = (static_cast<double>(rng() % 1000000) + 0.5) / 1e6;
      const auto c = static_cast<std::size_t>(-std::log(u) * model.spread) % k;
      node = node * k + 1 + c;  // breadth-first ids of a full tree
    }
    image.push_back(Perturb(t.descriptor[node], 6, rng));
  }
  return image;
}

void BenchFiles(const Vocabulary& voc, const std::string& dir) {
  const std::string txt = dir + "/bench.txt", bin = dir + "/bench.fvoc";
  auto t0 = Clock::now();
  WriteVocabulary(voc, txt, VocabFormat::kText);
  const double write_txt = MsSince(t0);
  t0 = Clock::now();
  WriteVocabulary(voc, bin, VocabFormat::kBinary);
  const double write_bin = MsSince(t0);
  t0 = Clock::now();
  const Vocabulary from_txt = ReadVocabulary(txt);
  const double read_txt = MsSince(t0);
  double read_bin = 1e9;
  for (int i = 0; i < 5; ++i) {  // best of 5, file in the page cache
    t0 = Clock::now();
    const Vocabulary from_bin = ReadVocabulary(bin);
    read_bin = std::min(read_bin, MsSince(t0));
  }
  std::printf(
      "  files      text %.1f MB: write %.0f ms, load %.0f ms | binary %.1f MB: write %.0f ms, "
      "load %.1f ms (best of 5)%s\n",
      static_cast<double>(std::filesystem::file_size(txt)) / 1e6, write_txt, read_txt,
      static_cast<double>(std::filesystem::file_size(bin)) / 1e6, write_bin, read_bin,
      VocabularyChecksum(from_txt) == VocabularyChecksum(voc) ? "" : "  CHECKSUM MISMATCH");
  std::filesystem::remove(txt);
  std::filesystem::remove(bin);
}

void BenchTransform(const Vocabulary& voc, const ImageModel& model, std::mt19937_64& rng) {
  const int n = 50;
  std::vector<Descriptors> images;
  for (int i = 0; i < n; ++i)
    images.push_back(SyntheticImage(voc, model, rng));
  auto t0 = Clock::now();
  std::size_t words = 0;
  for (const Descriptors& image : images)
    words += voc.Transform(image).size();
  const double bow_ms = MsSince(t0) / n;
  t0 = Clock::now();
  for (const Descriptors& image : images)
    voc.Transform(image, 4);
  const double di_ms = MsSince(t0) / n;
  std::printf(
      "  transform  %.3f ms/image, %.0f distinct words of 2000 features; with direct index "
      "(levels_up 4) %.3f ms/image\n",
      bow_ms, static_cast<double>(words) / n, di_ms);
}

void BenchQuery(const Vocabulary& voc, const ImageModel& model, std::size_t max_db,
                std::mt19937_64& rng) {
  Database db(voc, false);
  std::vector<BowVector> queries;
  for (int i = 0; i < 20; ++i)
    queries.push_back(voc.Transform(SyntheticImage(voc, model, rng)));
  for (const std::size_t size : {std::size_t{100}, std::size_t{1000}, std::size_t{10000}}) {
    if (size > max_db) break;
    while (db.Size() < size) {
      db.Add(voc.Transform(SyntheticImage(voc, model, rng)), {},
             {db.Size(), 0.1 * static_cast<double>(db.Size())});
    }
    std::size_t postings = 0;
    for (const BowVector& q : queries) {
      for (const BowEntry& e : q)
        postings += db.Postings(e.word).size();
    }
    auto t0 = Clock::now();
    for (const BowVector& q : queries)
      db.Query(q, 500);
    const double q500 = MsSince(t0) / static_cast<double>(queries.size());
    t0 = Clock::now();
    for (const BowVector& q : queries)
      db.Query(q);
    const double qall = MsSince(t0) / static_cast<double>(queries.size());
    std::printf(
        "  query      %5zu entries: %.3f ms (max_results 500), %.3f ms (all); %.0f postings "
        "visited, %.0f shared words per entry\n",
        size, q500, qall, static_cast<double>(postings) / static_cast<double>(queries.size()),
        static_cast<double>(postings) / static_cast<double>(queries.size() * size));
  }
}

void BenchTraining(std::mt19937_64& rng) {
  const Vocabulary shape = SyntheticTree(10, 5, rng);
  std::vector<Descriptors> images;
  for (int i = 0; i < 100; ++i)
    images.push_back(SyntheticImage(shape, {"", 2.5}, rng));
  TrainingOptions o;  // k 10, L 5
  const int hw = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  std::string first;
  for (const int threads : {1, hw}) {
    o.threads = threads;
    std::mt19937_64 train_rng(1);
    const furrow::Stopwatch wall;  // wall time: several threads
    const Vocabulary voc = Train(images, o, train_rng);
    const double ms = wall.ElapsedMs();
    const std::string bytes = FormatBinary(voc);
    if (first.empty()) first = bytes;
    std::printf(
        "  train      100 images x 2000, k 10, L 5: %.1f s wall on %d thread(s), %zu words%s\n",
        ms / 1000.0, threads, voc.WordCount(), bytes == first ? "" : "  NOT DETERMINISTIC");
    if (hw == 1) break;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const std::string dir = std::filesystem::temp_directory_path().string();
  std::mt19937_64 rng(2024);
  std::printf(
      "furrow_vocab_bench: targets transform < 2 ms/image, query < 1 ms at 1000 entries "
      "and < 5 ms at 10000, binary load of 10^6 words < 300 ms (one core)\n"
      "times are thread CPU time unless marked wall\n");
  std::vector<Vocabulary> vocabularies;
  for (const int L : {5, 6}) {
    if (quick && L == 6) break;
    const auto t0 = Clock::now();
    vocabularies.push_back(SyntheticTree(10, L, rng));
    const Vocabulary& voc = vocabularies.back();
    std::printf("vocabulary k 10, L %d: %zu words, %zu nodes (built in %.0f ms)\n", L,
                voc.WordCount(), voc.NodeCount(), MsSince(t0));
    BenchFiles(voc, dir);  // first, as in a program that starts by loading its vocabulary
  }
  // "simulator-like": furrow_default.fvoc on `furrow simulate` logs shares ~90-100 words
  // between images of a log 7 s apart, as spread 5 does on the 10^5-word tree.
  const ImageModel models[] = {
      {"uniform", 1e9}, {"simulator-like (spread 5)", 5.0}, {"skewed (spread 2.5)", 2.5}};
  for (const Vocabulary& voc : vocabularies) {
    for (const ImageModel& model : models) {
      std::printf("k 10, L %d, images %s\n", voc.params().L, model.name);
      BenchTransform(voc, model, rng);
      BenchQuery(voc, model, quick ? 1000 : 10000, rng);
    }
  }
  BenchTraining(rng);
  return 0;
}
