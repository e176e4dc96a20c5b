#include "pose/parts_detector.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <sstream>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "pose/distance_transform.hpp"
#include "pose/filter_responses.hpp"
#include "pose/kernel_variant.hpp"
#include "util/error.hpp"
#include "util/limits.hpp"

namespace mvreid {

void checkDetectOptions(const DetectOptions& d) {
  const auto number = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return std::string(text);
  };
  if (d.scales.empty()) throw Error("", "", "scales", "expected at least one detection scale");
  for (double s : d.scales)
    if (!(s > 0) || !std::isfinite(s))
      throw Error("", "", "scales", "expected positive detection scales but got " + number(s));
  if (!d.downscale && d.scales != std::vector<double>{1.0})
    throw Error("", "", "scales", "applies to downscaled detection (scales of the target size)");
  // Plain values, not a structured binding: clang 14 cannot capture those in a lambda.
  const double smallest = *std::min_element(d.scales.begin(), d.scales.end());
  const double largest = *std::max_element(d.scales.begin(), d.scales.end());
  const auto size = [&](double value, const char* option) {
    // The image is scaled to the target before detection: beyond the image limit it could not be held.
    if (d.downscale && (!(value * smallest >= 16) || !(value * largest <= kMaxImageSide)))
      throw Error("", "", option, "expected a detection size from 16 to " + std::to_string(kMaxImageSide) +
                                      " pixels (at every scale) but got " + number(value));
  };
  size(d.targetWidth, "target_width");
  size(d.targetHeight, "target_height");
  if (d.nms && !(d.nmsOverlap > 0 && d.nmsOverlap <= 1))
    throw Error("", "", "nms", "expected an overlap in (0, 1] but got " + number(d.nmsOverlap));
  if (!std::isfinite(d.threshold)) throw Error("", "", "threshold", "expected a finite root score threshold");
  if (d.threads < 1 || d.threads > 256) throw Error("", "", "threads", "expected 1 to 256 threads but got " + std::to_string(d.threads));
}

const OptionSet<DetectOptions>& detectOptionSet() {
  static const OptionSet<DetectOptions> set = [] {
    OptionSet<DetectOptions> s;
    const std::string g = MVREID_OPTION_TEXT("options", "Detector");
    s.add(option("target_width", OptionKind::Number, g, MVREID_OPTION_TEXT("options", "Detection width"),
                 MVREID_OPTION_TEXT("options", "Images are downscaled to fit this size before detection"))
              .withUnit("px")
              .inRange(16, kMaxImageSide)
              .recordedIn("detector_options")
              .describedAs("%1x%{target_height}", true),
          [](auto& d) -> auto& { return d.targetWidth; });
    s.add(option("target_height", OptionKind::Number, g, MVREID_OPTION_TEXT("options", "Detection height"),
                 MVREID_OPTION_TEXT("options", "Images are downscaled to fit this size before detection"))
              .withUnit("px")
              .inRange(16, kMaxImageSide)
              .recordedIn("detector_options"),
          [](auto& d) -> auto& { return d.targetHeight; });
    s.add(option("scales", OptionKind::Numbers, g, MVREID_OPTION_TEXT("options", "Detection scales"),
                 MVREID_OPTION_TEXT("options",
                                    "Detection sizes relative to the target, separated by commas (e.g. 1,1.5,2): "
                                    "people too small for the model at the target size are found at a larger one"))
              .inRange(0.01, std::nullopt)
              .recordedIn("detector_options")
              .describedAs("scales %1"),
          [](auto& d) -> auto& { return d.scales; });
    s.add(
        option("nms", OptionKind::Number, g, MVREID_OPTION_TEXT("options", "NMS overlap"),
               MVREID_OPTION_TEXT("options", "Non-maximum suppression with this overlap (the original uses 0.1); off "
                                             "keeps the candidates around each person for grouping"))
            .inRange(0.001, 1)
            .unsetMeans(MVREID_OPTION_TEXT("options", "off"))
            .recordedIn("detector_options")
            .describedAs("nms %1")
            .describedUnsetAs("no nms"),
        [](const DetectOptions& d) -> OptionValue { return d.nms ? OptionValue(d.nmsOverlap) : OptionValue(); },
        [](DetectOptions& d, const OptionValue& v) {
          d.nms = std::holds_alternative<double>(v);
          if (d.nms) d.nmsOverlap = std::get<double>(v);
        });
    s.add(option("candidates", OptionKind::Integer, g, MVREID_OPTION_TEXT("options", "Detector candidates per view"),
                 MVREID_OPTION_TEXT("options", "Candidates the detector keeps per view before grouping"))
              .inRange(1, kMaxDetectionsPerView)
              .recordedIn("detector_options")
              .describedAs("%1 candidates", true),
          [](auto& d) -> auto& { return d.topK; });
    s.add(option("threshold", OptionKind::Number, g, MVREID_OPTION_TEXT("options", "Root threshold"),
                 MVREID_OPTION_TEXT("options", "Root score threshold of the detector"))
              .recordedIn("detector_options"),
          [](auto& d) -> auto& { return d.threshold; });
    s.add(option("threads", OptionKind::Integer, g, MVREID_OPTION_TEXT("options", "Detection threads"),
                 MVREID_OPTION_TEXT("options", "Threads of the detector"))
              .inRange(1, 256)
              .commandLineOnly(),
          [](auto& d) -> auto& { return d.threads; });
    return s;
  }();
  return set;
}

struct PartsDetector::Packed {
  PackedFilters filters;
};

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// A process-wide pool of worker threads, so that per-thread workspaces (thread_local) live
// across detections instead of being reallocated and faulted in every time.
class WorkerPool {
public:
  static WorkerPool& instance() {
    static WorkerPool pool;
    return pool;
  }

  // Runs fn(i) for i in [0, n) on the caller and up to threads - 1 workers, tasks in order.
  void run(int n, int threads, const std::function<void(int)>& fn) {
    threads = std::clamp(threads, 1, std::max(n, 1));
    std::unique_lock<std::mutex> submit(submitMutex_, std::try_to_lock);
    if (threads == 1 || !submit.owns_lock()) {  // busy with another caller: run here
      for (int i = 0; i < n; ++i) fn(i);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      while (static_cast<int>(workers_.size()) < threads - 1) workers_.emplace_back([this] { loop(); });
      job_ = &fn;
      next_ = 0;
      count_ = n;
      wanted_ = threads - 1;
      active_ = 0;
      ++generation_;
    }
    cv_.notify_all();
    work(fn);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return active_ == 0 && wanted_ == 0; });
    job_ = nullptr;
  }

  ~WorkerPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
    for (auto& t : workers_) t.join();
  }

private:
  void work(const std::function<void(int)>& fn) {
    for (int i = next_++; i < count_; i = next_++) fn(i);
  }
  void loop() {
    std::uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      cv_.wait(lock, [&] { return stop_ || (generation_ != seen && wanted_ > 0); });
      if (stop_) return;
      seen = generation_;
      --wanted_;
      ++active_;
      const auto* fn = job_;
      lock.unlock();
      work(*fn);
      lock.lock();
      --active_;
      if (active_ == 0 && wanted_ == 0) done_.notify_all();
    }
  }

  std::mutex submitMutex_, mutex_;
  std::condition_variable cv_, done_;
  std::vector<std::thread> workers_;
  const std::function<void(int)>* job_ = nullptr;
  std::atomic<int> next_{0};
  int count_ = 0, wanted_ = 0, active_ = 0;
  std::uint64_t generation_ = 0;
  bool stop_ = false;
};

void parallelFor(int n, int threads, const std::function<void(int)>& fn) { WorkerPool::instance().run(n, threads, fn); }

// Per part of a component: the pyramid level offset and what message passing needs.
struct PartInfo {
  int levelOffset = 0;  // levels below the root (scale * interval)
  int step = 1;
  int sizy = 0, sizx = 0;
};

std::vector<PartInfo> partInfos(const PartsModel& model, int c) {
  const auto& comp = model.components[c];
  std::vector<PartInfo> info(comp.size());
  std::vector<int> scale(comp.size(), 0);
  for (std::size_t k = 0; k < comp.size(); ++k) {
    const auto& p = comp[k];
    const auto& f = model.filters[p.filterIds[0]];
    info[k].sizy = f.sizy;
    info[k].sizx = f.sizx;
    if (k == 0) continue;
    int ds = 0;
    for (int d : p.defIds)
      if (d >= 0) ds = model.defs[d].anchorScale;
    scale[k] = ds + scale[p.parent];
    info[k].step = 1 << ds;
    info[k].levelOffset = scale[k] * model.interval;
  }
  return info;
}

struct Candidate {
  double score;
  int x, y, mix;  // root grid, 0-based
};

// Pointers of one part on its parent's grid, per parent mixture: [l][y][x].
struct PartPointers {
  int rows = 0, cols = 0;
  std::vector<int32_t> ix, iy;
  std::vector<int8_t> ik;
};

// Scores and pointers of one (root level, component) after message passing.
struct LevelResult {
  int rows = 0, cols = 0;
  std::vector<double> rscore;
  std::vector<int8_t> rmix;
  std::vector<PartPointers> ptr;  // per part (index 0 unused)
  std::vector<int> level;         // pyramid level of each part
};

// Buffers of one worker thread, kept across levels and detections.
struct MessageWorkspace {
  LevelResult lr;
  std::vector<std::vector<double>> score;
  DistanceTransformWorkspace dt;
  std::vector<double> best;
  std::vector<float> fscore;
};

}  // namespace

const std::array<int, kJointCount>& parse26JointParts() {
  // Project order: head, neck, r shoulder, r elbow, r wrist, l shoulder, l elbow, l wrist,
  // r hip, r knee, r ankle, l hip, l knee, l ankle <- parts 1, 2, 3, 5, 7, 15, 17, 19, 10, 12,
  // 14, 22, 24, 26 of the PARSE model (1-based).
  static const std::array<int, kJointCount> map = {0, 1, 2, 4, 6, 14, 16, 18, 9, 11, 13, 21, 23, 25};
  return map;
}

Skeleton2D partsToSkeleton(const std::vector<PartBox>& parts, const std::array<int, kJointCount>& jointParts) {
  Skeleton2D s;
  for (int j = 0; j < kJointCount; ++j) {
    const int p = jointParts[j];
    if (p < 0 || p >= static_cast<int>(parts.size())) continue;
    const auto& b = parts[p];
    s.joints[j] = Eigen::Vector2d((b.x1 + b.x2) / 2.0, (b.y1 + b.y2) / 2.0);
    s.valid[j] = true;
  }
  return s;
}

std::vector<int> nonMaximumSuppression(const std::vector<PartsDetection>& dets, double overlap) {
  // Best first; equal scores keep their order (MATLAB's sort is stable, 'descend' included).
  std::vector<int> order(dets.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return dets[a].score > dets[b].score; });
  if (order.size() > static_cast<std::size_t>(kNmsMaxCandidates)) order.resize(kNmsMaxCandidates);
  const int n = static_cast<int>(order.size());
  if (n == 0) return {};
  const int np = static_cast<int>(dets[order[0]].parts.size());
  // Part boxes of the ordered candidates, one row of np per candidate.
  std::vector<double> x1(static_cast<std::size_t>(n) * np), y1(x1.size()), x2(x1.size()), y2(x1.size()), area(x1.size());
  for (int i = 0; i < n; ++i) {
    const auto& parts = dets[order[i]].parts;
    for (int p = 0; p < np && p < static_cast<int>(parts.size()); ++p) {
      const auto& b = parts[p];
      const std::size_t o = static_cast<std::size_t>(i) * np + p;
      x1[o] = b.x1;
      y1[o] = b.y1;
      x2[o] = b.x2;
      y2[o] = b.y2;
      area[o] = (b.x2 - b.x1 + 1) * (b.y2 - b.y1 + 1);
    }
  }
  std::vector<int> remaining(n), pick;
  std::iota(remaining.begin(), remaining.end(), 0);
  while (!remaining.empty()) {
    const int i = remaining.front();
    pick.push_back(order[i]);
    std::vector<int> keep;
    keep.reserve(remaining.size());
    for (std::size_t r = 1; r < remaining.size(); ++r) {
      const int j = remaining[r];
      // The part of j most covered by the picked candidate, over j's own part area.
      double o = 0;
      for (int p = 0; p < np; ++p) {
        const std::size_t oi = static_cast<std::size_t>(i) * np + p, oj = static_cast<std::size_t>(j) * np + p;
        const double w = std::max(0.0, std::min(x2[oi], x2[oj]) - std::max(x1[oi], x1[oj]) + 1);
        const double h = std::max(0.0, std::min(y2[oi], y2[oj]) - std::max(y1[oi], y1[oj]) + 1);
        o = std::max(o, w * h / area[oj]);
      }
      if (!(o > overlap)) keep.push_back(j);
    }
    remaining.swap(keep);
  }
  return pick;
}

PartsDetector::PartsDetector(PartsModel model) : model_(std::move(model)) {
  validatePartsModel(model_);
  activeKernelVariant();  // a wrong MVREID_KERNELS fails here, naming it, not in the middle of a detection
  auto packed = std::make_shared<Packed>();
  packed->filters = packFilters(model_.filters);
  packed_ = packed;
  hasJointMap_ = model_.partCount() == 26;
}

PoseCandidate PartsDetector::toCandidate(const PartsDetection& d) const {
  PoseCandidate c;
  c.parts = d.parts;
  c.score = d.score;
  c.component = d.component;
  if (hasJointMap_) c.skeleton = partsToSkeleton(d.parts, parse26JointParts());
  return c;
}

std::vector<PartsDetection> PartsDetector::detectAll(const RgbImage& image, double threshold, int threads,
                                                     DetectionTimings* timings) const {
  const auto t0 = Clock::now();
  const FeaturePyramid pyra = buildFeaturePyramid(image, model_, threads);
  if (timings) timings->pyramid = msSince(t0);
  return detectAll(pyra, threshold, threads, timings);
}

namespace {

// Sizes a per-thread buffer for n elements, never shrinking it: levels go from large to small
// and the next detection starts large again, and growing back would zero the buffer each time.
template <typename T>
T* atLeast(std::vector<T>& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
  return v.data();
}

// Message passing for one root level and component; collects root positions >= threshold.
void passMessages(const PartsModel& model, int c, const std::vector<PartInfo>& info, const FeaturePyramid& pyra,
                  const std::vector<std::vector<ResponseMap>>& resp, int rlevel, MessageWorkspace& mw) {
  LevelResult& out = mw.lr;
  const auto& comp = model.components[c];
  const int np = static_cast<int>(comp.size());
  out.level.assign(np, 0);
  for (int k = 0; k < np; ++k) out.level[k] = rlevel - info[k].levelOffset;
  // Local scores of every part (double, mixture planes).
  auto& score = mw.score;
  if (static_cast<int>(score.size()) < np) score.resize(np);
  std::vector<int> rows(np), cols(np);
  for (int k = 0; k < np; ++k) {
    const auto& part = comp[k];
    const int K = part.mixtures();
    const auto& r0 = resp[out.level[k]][part.filterIds[0]];
    rows[k] = r0.rows;
    cols[k] = r0.cols;
    const std::size_t N = static_cast<std::size_t>(rows[k]) * cols[k];
    atLeast(score[k], N * K);
    for (int m = 0; m < K; ++m) {
      const auto& r = resp[out.level[k]][part.filterIds[m]];
      std::copy(r.data.begin(), r.data.end(), score[k].begin() + N * m);
    }
  }
  out.ptr.resize(np);
  auto& ws = mw.dt;
  auto& best = mw.best;
  for (int k = np - 1; k >= 1; --k) {
    const auto& child = comp[k];
    const int par = child.parent;
    const int K = child.mixtures(), L = comp[par].mixtures();
    const int Ny = rows[par], Nx = cols[par];
    const std::size_t N = static_cast<std::size_t>(Ny) * Nx;
    const std::size_t Nc = static_cast<std::size_t>(rows[k]) * cols[k];
    auto& pp = out.ptr[k];
    pp.rows = Ny;
    pp.cols = Nx;
    // Every cell is written below (each parent mixture allows some child mixture).
    atLeast(pp.ix, N * L);
    atLeast(pp.iy, N * L);
    atLeast(pp.ik, N * L);
    atLeast(best, N);
    const int step = info[k].step;
    auto& fscore = mw.fscore;
    std::copy(score[k].begin(), score[k].begin() + static_cast<std::ptrdiff_t>(Nc * K), atLeast(fscore, Nc * K));
    const int virtpady = (step - 1) * pyra.pady, virtpadx = (step - 1) * pyra.padx;
    for (int l = 0; l < L; ++l) {
      bool first = true;
      double* msg = best.data();
      int32_t* pix = pp.ix.data() + N * l;
      int32_t* piy = pp.iy.data() + N * l;
      int8_t* pik = pp.ik.data() + N * l;
      for (int m = 0; m < K; ++m) {
        const int d = child.defIds[static_cast<std::size_t>(l) * K + m];
        if (d < 0) continue;  // mixture pair not allowed
        const auto& def = model.defs[d];
        const double b = model.biases[child.biasIds[static_cast<std::size_t>(l) * K + m]];
        // Anchors are 1-based in the file.
        const int offx = def.anchorX - virtpadx - 1, offy = def.anchorY - virtpady - 1;
        // First mixture wins ties, as MATLAB's max.
        shiftDistanceTransformMaxF(fscore.data() + Nc * m, rows[k], cols[k], def.w, offx, offy, Nx, Ny, step, b, m,
                                   first, msg, pix, piy, pik, ws);
        first = false;
      }
      double* ps = score[par].data() + N * l;
      for (std::size_t i = 0; i < N; ++i) ps[i] = ps[i] + msg[i];
    }
  }
  // Root bias and best root mixture.
  const auto& root = comp[0];
  const int K = root.mixtures();
  const std::size_t N = static_cast<std::size_t>(rows[0]) * cols[0];
  out.rows = rows[0];
  out.cols = cols[0];
  atLeast(out.rscore, N);
  atLeast(out.rmix, N);
  for (int m = 0; m < K; ++m) {
    const double b = model.biases[root.biasIds.size() == 1 ? root.biasIds[0] : root.biasIds[m]];
    const double* s = score[0].data() + N * m;
    for (std::size_t i = 0; i < N; ++i) {
      const double v = s[i] + b;
      if (m == 0 || v > out.rscore[i]) {
        out.rscore[i] = v;
        out.rmix[i] = static_cast<int8_t>(m);
      }
    }
  }
}

PartsDetection backtrack(const PartsModel& model, int c, const std::vector<PartInfo>& info, const FeaturePyramid& pyra,
                         const LevelResult& lr, int rlevel, int x, int y, int mix, double score) {
  const auto& comp = model.components[c];
  const int np = static_cast<int>(comp.size());
  PartsDetection d;
  d.parts.resize(np);
  d.component = c;
  d.score = score;
  d.level = rlevel;
  std::vector<int> xs(np), ys(np), ms(np);
  for (int k = 0; k < np; ++k) {
    if (k == 0) {
      xs[0] = x;
      ys[0] = y;
      ms[0] = mix;
    } else {
      const int par = comp[k].parent;
      const auto& p = lr.ptr[k];
      const std::size_t i = (static_cast<std::size_t>(ms[par]) * p.rows + ys[par]) * p.cols + xs[par];
      xs[k] = p.ix[i];
      ys[k] = p.iy[i];
      ms[k] = p.ik[i];
    }
    const double scale = pyra.scales[lr.level[k]];
    auto& b = d.parts[k];
    b.x1 = (xs[k] - pyra.padx) * scale;
    b.y1 = (ys[k] - pyra.pady) * scale;
    b.x2 = b.x1 + info[k].sizx * scale - 1;
    b.y2 = b.y1 + info[k].sizy * scale - 1;
    b.mixture = ms[k];
  }
  return d;
}

}  // namespace

// maxPerLevel > 0 keeps, per root level and component, only that many best candidates (in
// their original order): enough for a global top-k.
static std::vector<PartsDetection> detectImpl(const PartsModel& model, const PackedFilters& filters,
                                              const FeaturePyramid& pyra, double threshold, int threads,
                                              int maxPerLevel, DetectionTimings* timings) {
  const int levels = static_cast<int>(pyra.levels.size());
  auto t0 = Clock::now();
  std::vector<std::vector<ResponseMap>> resp(levels);
  for (int l = 0; l < levels; ++l) allocateResponses(pyra.levels[l], filters, resp[l]);
  {
    // Tasks (level, group, block), big levels first.
    struct Task {
      int level, group, block;
    };
    std::vector<Task> tasks;
    for (int l = 0; l < levels; ++l)
      for (int g = 0; g < static_cast<int>(filters.groups.size()); ++g)
        for (int b = 0; b < filters.groups[g].blocks(); ++b) tasks.push_back({l, g, b});
    std::stable_sort(tasks.begin(), tasks.end(), [&](const Task& a, const Task& b) {
      return pyra.levels[a.level].data.size() > pyra.levels[b.level].data.size();
    });
    parallelFor(static_cast<int>(tasks.size()), threads, [&](int i) {
      const auto& t = tasks[i];
      computeResponseBlock(pyra.levels[t.level], filters, t.group, t.block, resp[t.level]);
    });
  }
  if (timings) timings->filters = msSince(t0);

  const int nc = static_cast<int>(model.components.size());
  std::vector<std::vector<PartInfo>> infos(nc);
  for (int c = 0; c < nc; ++c) infos[c] = partInfos(model, c);

  // One job per (root level, component), in the original's order; bigger levels first.
  const int jobs = levels * nc;
  std::vector<std::vector<PartsDetection>> found(jobs);
  std::vector<double> msgMs(jobs, 0.0), btMs(jobs, 0.0);
  std::vector<int> order(jobs);
  std::iota(order.begin(), order.end(), 0);
  parallelFor(jobs, threads, [&](int j) {
    const int rlevel = j / nc, c = j % nc;
    const auto& info = infos[c];
    for (const auto& pi : info)
      if (rlevel - pi.levelOffset < 0) return;  // a part would fall below the finest level
    const auto tm = Clock::now();
    thread_local MessageWorkspace mw;
    passMessages(model, c, info, pyra, resp, rlevel, mw);
    const LevelResult& lr = mw.lr;
    msgMs[j] = msSince(tm);
    const auto tb = Clock::now();
    std::vector<Candidate> cand;
    for (int x = 0; x < lr.cols; ++x)
      for (int y = 0; y < lr.rows; ++y) {
        const std::size_t i = static_cast<std::size_t>(y) * lr.cols + x;
        if (lr.rscore[i] >= threshold) cand.push_back({lr.rscore[i], x, y, lr.rmix[i]});
      }
    // The original skips a level with a single candidate (its `length(X) > 1` test).
    if (cand.size() > 1) {
      if (maxPerLevel > 0 && static_cast<int>(cand.size()) > maxPerLevel) {
        std::vector<int> idx(cand.size());
        std::iota(idx.begin(), idx.end(), 0);
        std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return cand[a].score > cand[b].score; });
        idx.resize(maxPerLevel);
        std::sort(idx.begin(), idx.end());
        std::vector<Candidate> kept;
        for (int i : idx) kept.push_back(cand[i]);
        cand.swap(kept);
      }
      for (const auto& cd : cand)
        found[j].push_back(backtrack(model, c, info, pyra, lr, rlevel, cd.x, cd.y, cd.mix, cd.score));
    }
    btMs[j] = msSince(tb);
  });
  std::vector<PartsDetection> all;
  for (auto& f : found)
    for (auto& d : f) all.push_back(std::move(d));
  if (timings) {
    // Wall-clock shares of the parallel stage, split by the summed per-job times.
    const double msg = std::accumulate(msgMs.begin(), msgMs.end(), 0.0);
    const double bt = std::accumulate(btMs.begin(), btMs.end(), 0.0);
    const double wall = msSince(t0) - timings->filters;
    const double sum = msg + bt;
    timings->messages = sum > 0 ? wall * msg / sum : 0;
    timings->backtrack = sum > 0 ? wall * bt / sum : 0;
  }
  return all;
}

std::vector<PartsDetection> PartsDetector::detectAll(const FeaturePyramid& pyramid, double threshold, int threads,
                                                     DetectionTimings* timings) const {
  return detectImpl(model_, packed_->filters, pyramid, threshold, threads, 0, timings);
}

std::vector<PartsDetection> PartsDetector::detectParts(const cv::Mat& bgrImage, const DetectOptions& options,
                                                       DetectionTimings* timings) const {
  if (bgrImage.empty()) throw Error("", "", "image", "is empty");
  if (options.scales.size() == 1 && options.scales[0] == 1.0) return detectPartsAtSize(bgrImage, options, timings);
  DetectionTimings local;
  DetectionTimings& tm = timings ? *timings : local;
  tm = {};
  std::vector<PartsDetection> merged;
  for (double s : options.scales) {
    DetectOptions at = options;
    at.scales = {1.0};
    at.targetWidth *= s;
    at.targetHeight *= s;
    DetectionTimings t;
    for (auto& d : detectPartsAtSize(bgrImage, at, &t)) merged.push_back(std::move(d));
    tm.resize += t.resize;
    tm.pyramid += t.pyramid;
    tm.filters += t.filters;
    tm.messages += t.messages;
    tm.backtrack += t.backtrack;
    tm.nms += t.nms;
    tm.total += t.total;
  }
  std::stable_sort(merged.begin(), merged.end(),
                   [](const PartsDetection& a, const PartsDetection& b) { return a.score > b.score; });
  return merged;
}

std::vector<PartsDetection> PartsDetector::detectPartsAtSize(const cv::Mat& bgrImage, const DetectOptions& options,
                                                             DetectionTimings* timings) const {
  const auto t0 = Clock::now();
  DetectionTimings local;
  DetectionTimings& tm = timings ? *timings : local;
  tm = {};
  cv::Mat work = bgrImage;
  double f = 1.0;
  if (options.downscale && options.targetWidth > 0 && options.targetHeight > 0) {
    f = std::max(options.targetWidth / bgrImage.cols, options.targetHeight / bgrImage.rows);
    if (f < 1.0) {
      const auto tr = Clock::now();
      cv::resize(bgrImage, work, cv::Size(), f, f, cv::INTER_AREA);
      tm.resize = msSince(tr);
    } else {
      f = 1.0;
    }
  }
  const auto tp = Clock::now();
  const FeaturePyramid pyra = buildFeaturePyramid(rgbImageFromMat(work), model_, options.threads);
  tm.pyramid = msSince(tp);
  const int perLevel = options.nms ? 0 : std::max(options.topK, 0);
  auto dets = detectImpl(model_, packed_->filters, pyra, options.threshold, options.threads, perLevel, &tm);
  std::vector<int> keep;
  if (options.nms) {
    const auto tn = Clock::now();
    keep = nonMaximumSuppression(dets, options.nmsOverlap);
    tm.nms = msSince(tn);
  } else {
    keep.resize(dets.size());
    std::iota(keep.begin(), keep.end(), 0);
    std::stable_sort(keep.begin(), keep.end(), [&](int a, int b) { return dets[a].score > dets[b].score; });
  }
  if (options.topK > 0 && static_cast<int>(keep.size()) > options.topK) keep.resize(options.topK);
  std::vector<PartsDetection> out;
  out.reserve(keep.size());
  // Back to input pixels by 1/f, as the method does.
  const double inv = 1.0 / f;
  for (int i : keep) {
    PartsDetection d = dets[i];
    if (f != 1.0)
      for (auto& b : d.parts) {
        b.x1 *= inv;
        b.y1 *= inv;
        b.x2 *= inv;
        b.y2 *= inv;
      }
    out.push_back(std::move(d));
  }
  tm.total = msSince(t0);
  return out;
}

ViewCandidates PartsDetector::detect(const cv::Mat& bgrImage, const DetectOptions& options,
                                     DetectionTimings* timings) const {
  ViewCandidates out;
  for (const auto& d : detectParts(bgrImage, options, timings)) out.push_back(toCandidate(d));
  return out;
}

}  // namespace mvreid
