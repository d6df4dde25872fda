#include "afsmc_io/campaign_results.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "afsmc_io/byte_codec.hpp"

namespace afsmc::io {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::int64_t kMagic = 0x41465343'52455331;  // "AFSCRES1"
}  // namespace

// --- EnvelopeAccumulator ---------------------------------------------------------------------

EnvelopeAccumulator::EnvelopeAccumulator(std::size_t points, std::size_t columns)
    : points_(points),
      columns_(columns),
      min_(columns, std::vector<double>(points, kNaN)),
      max_(columns, std::vector<double>(points, kNaN)),
      count_(columns, std::vector<std::int64_t>(points, 0)) {}

void EnvelopeAccumulator::add(std::int64_t index, const std::vector<std::vector<double>>& samples) {
  if (samples.size() != columns_) throw std::invalid_argument("envelope: wrong column count");
  const std::lock_guard<std::mutex> lock(*mutex_);
  ++runs_;
  for (std::size_t c = 0; c < columns_; ++c) {
    const std::vector<double>& s = samples[c];
    for (std::size_t j = 0; j < std::min(points_, s.size()); ++j) {
      if (std::isnan(s[j])) continue;
      min_[c][j] = count_[c][j] == 0 ? s[j] : std::min(min_[c][j], s[j]);
      max_[c][j] = count_[c][j] == 0 ? s[j] : std::max(max_[c][j], s[j]);
      ++count_[c][j];
    }
  }
  if (index < kQuantileRuns) {
    const auto at = std::lower_bound(sample_.begin(), sample_.end(), index,
                                     [](const auto& e, std::int64_t i) { return e.first < i; });
    sample_.insert(at, {index, samples});
  }
}

void EnvelopeAccumulator::merge(const EnvelopeAccumulator& other) {
  if (other.runs_ == 0) return;
  if (columns_ == 0 && runs_ == 0) {
    *this = EnvelopeAccumulator(other.points_, other.columns_);
  }
  if (other.points_ != points_ || other.columns_ != columns_)
    throw std::invalid_argument("envelope: merging different grids");
  const std::lock_guard<std::mutex> lock(*mutex_);
  runs_ += other.runs_;
  for (std::size_t c = 0; c < columns_; ++c)
    for (std::size_t j = 0; j < points_; ++j) {
      if (other.count_[c][j] == 0) continue;
      const bool empty = count_[c][j] == 0;
      min_[c][j] = empty ? other.min_[c][j] : std::min(min_[c][j], other.min_[c][j]);
      max_[c][j] = empty ? other.max_[c][j] : std::max(max_[c][j], other.max_[c][j]);
      count_[c][j] += other.count_[c][j];
    }
  for (const auto& entry : other.sample_) {
    const auto at = std::lower_bound(sample_.begin(), sample_.end(), entry.first,
                                     [](const auto& e, std::int64_t i) { return e.first < i; });
    sample_.insert(at, entry);
  }
}

EnvelopeBands EnvelopeAccumulator::bands(std::size_t column) const {
  std::vector<const std::vector<double>*> runs;
  runs.reserve(sample_.size());
  for (const auto& entry : sample_)
    runs.push_back(&entry.second.at(column));
  EnvelopeBands b = envelope_bands(runs, points_);  // quantile_count: of the sample
  b.min = min_.at(column);
  b.max = max_.at(column);
  b.count = count_.at(column);
  return b;
}

void EnvelopeAccumulator::encode(std::string& out) const {
  bytes::put<std::int64_t>(out, static_cast<std::int64_t>(points_));
  bytes::put<std::int64_t>(out, static_cast<std::int64_t>(columns_));
  bytes::put<std::int64_t>(out, runs_);
  for (std::size_t c = 0; c < columns_; ++c) {
    bytes::put_span<double>(out, min_[c]);
    bytes::put_span<double>(out, max_[c]);
    bytes::put_span<std::int64_t>(out, count_[c]);
  }
  bytes::put<std::int64_t>(out, static_cast<std::int64_t>(sample_.size()));
  for (const auto& [index, samples] : sample_) {
    bytes::put<std::int64_t>(out, index);
    for (const std::vector<double>& s : samples)
      bytes::put_span<double>(out, s);
  }
}

void EnvelopeAccumulator::decode(std::string_view& in) {
  bytes::Reader r(in, "campaign results (envelope)");
  const auto points = r.get<std::int64_t>(), columns = r.get<std::int64_t>();
  if (points < 0 || columns < 0 || columns > 64) r.fail("malformed sizes");
  *this = EnvelopeAccumulator(static_cast<std::size_t>(points), static_cast<std::size_t>(columns));
  runs_ = r.get<std::int64_t>();
  const auto sized = [&](auto v) {
    if (v.size() != points_) r.fail("wrong envelope length");
    return v;
  };
  for (std::size_t c = 0; c < columns_; ++c) {
    min_[c] = sized(r.vector<double>());
    max_[c] = sized(r.vector<double>());
    count_[c] = sized(r.vector<std::int64_t>());
  }
  const auto n = r.get<std::int64_t>();
  if (n < 0 || n > kQuantileRuns) r.fail("malformed sample size");
  for (std::int64_t k = 0; k < n; ++k) {
    const auto index = r.get<std::int64_t>();
    std::vector<std::vector<double>> samples;
    for (std::size_t c = 0; c < columns_; ++c)
      samples.push_back(r.vector<double>());
    sample_.emplace_back(index, std::move(samples));
  }
}

// --- CampaignResults -------------------------------------------------------------------------

CampaignResults::CampaignResults(RunRange range, std::size_t vary_count,
                                 std::vector<CampaignMetric> metrics, std::size_t points,
                                 std::size_t channels)
    : range_(range),
      vary_count_(vary_count),
      metrics_(std::move(metrics)),
      outcome_(static_cast<std::size_t>(std::max<std::int64_t>(0, range.size())),
               static_cast<std::uint8_t>(RunOutcome::not_run)),
      passed_(outcome_.size(), 0),
      seed_(outcome_.size(), 0),
      values_(outcome_.size() * metrics_.size(), kNaN),
      drawn_(outcome_.size() * vary_count, kNaN),
      envelope_(points, channels) {}

void CampaignResults::put(const RunRecord& r) {
  if (!range_.contains(r.index)) throw std::out_of_range("campaign results: run out of range");
  const std::size_t k = slot(r.index);
  outcome_[k] = static_cast<std::uint8_t>(r.outcome);
  passed_[k] = r.acceptance_passed ? 1 : 0;
  seed_[k] = r.seed;
  const std::size_t m = metrics_.size();
  if (r.metrics.size() != m) throw std::invalid_argument("campaign results: wrong metric count");
  std::copy(r.metrics.begin(), r.metrics.end(),
            values_.begin() + static_cast<std::ptrdiff_t>(k * m));
  for (std::size_t v = 0; v < vary_count_; ++v)
    drawn_[k * vary_count_ + v] = v < r.drawn.size() ? r.drawn[v] : kNaN;
  if (!r.reason.empty()) {
    const std::lock_guard<std::mutex> lock(*reasons_mutex_);
    const auto at = std::lower_bound(reasons_.begin(), reasons_.end(), r.index,
                                     [](const auto& e, std::int64_t i) { return e.first < i; });
    reasons_.insert(at, {r.index, r.reason});
  }
  if (r.outcome == RunOutcome::finished && !r.envelope.empty()) envelope_.add(r.index, r.envelope);
}

void CampaignResults::fill_columns(std::size_t k, RunRecord& r) const {
  r.outcome = static_cast<RunOutcome>(outcome_[k]);
  r.acceptance_passed = passed_[k] != 0;
  r.seed = seed_[k];
  const std::size_t m = metrics_.size();
  r.metrics.assign(values_.begin() + static_cast<std::ptrdiff_t>(k * m),
                   values_.begin() + static_cast<std::ptrdiff_t>((k + 1) * m));
  r.drawn.assign(drawn_.begin() + static_cast<std::ptrdiff_t>(k * vary_count_),
                 drawn_.begin() + static_cast<std::ptrdiff_t>((k + 1) * vary_count_));
}

RunRecord CampaignResults::at(std::int64_t index) const {
  RunRecord r;
  r.index = index;
  r.metrics.assign(metrics_.size(), kNaN);
  if (!range_.contains(index)) return r;
  const std::size_t k = slot(index);
  fill_columns(k, r);
  const auto it = std::lower_bound(reasons_.begin(), reasons_.end(), index,
                                   [](const auto& e, std::int64_t i) { return e.first < i; });
  if (it != reasons_.end() && it->first == index) r.reason = it->second;
  return r;
}

void CampaignResults::for_each(const std::function<void(const RunRecord&)>& f) const {
  RunRecord r;
  auto reason = reasons_.begin();
  for (std::int64_t i = range_.begin; i < range_.end; ++i) {
    const std::size_t k = slot(i);
    if (static_cast<RunOutcome>(outcome_[k]) == RunOutcome::not_run) continue;
    r.index = i;
    fill_columns(k, r);
    while (reason != reasons_.end() && reason->first < i)
      ++reason;
    r.reason.clear();
    if (reason != reasons_.end() && reason->first == i) r.reason = reason->second;
    f(r);
  }
}

std::vector<double> CampaignResults::finished_metric(std::size_t m,
                                                     std::vector<std::int64_t>* indices) const {
  const auto finished = static_cast<std::size_t>(std::count(
      outcome_.begin(), outcome_.end(), static_cast<std::uint8_t>(RunOutcome::finished)));
  std::vector<double> values;
  values.reserve(finished);
  if (indices != nullptr) {
    indices->clear();
    indices->reserve(finished);
  }
  for (std::size_t k = 0; k < outcome_.size(); ++k) {
    if (static_cast<RunOutcome>(outcome_[k]) != RunOutcome::finished) continue;
    values.push_back(values_[k * metrics_.size() + m]);
    if (indices != nullptr) indices->push_back(range_.begin + static_cast<std::int64_t>(k));
  }
  return values;
}

void CampaignResults::merge(CampaignResults&& other) {
  if (other.range_.size() <= 0) return;
  if (range_.size() <= 0) {
    *this = std::move(other);
    return;
  }
  if (other.vary_count_ != vary_count_ || other.metrics_ != metrics_)
    throw std::invalid_argument("campaign results: merging different campaigns");
  const RunRange merged{std::min(range_.begin, other.range_.begin),
                        std::max(range_.end, other.range_.end)};
  CampaignResults all(merged, vary_count_, metrics_, envelope_.points(), envelope_.columns());
  for (const CampaignResults* part : {this, &other})
    part->for_each([&](const RunRecord& r) {
      if (all.outcome(r.index) != RunOutcome::not_run)
        throw std::invalid_argument("campaign results: a run is in both parts");
      all.put(r);
    });
  all.envelope_ = std::move(envelope_);
  all.envelope_.merge(other.envelope_);
  *this = std::move(all);
}

void CampaignResults::encode(std::string& out) const {
  bytes::put<std::int64_t>(out, kMagic);
  bytes::put<std::int64_t>(out, range_.begin);
  bytes::put<std::int64_t>(out, range_.end);
  bytes::put<std::int64_t>(out, static_cast<std::int64_t>(vary_count_));
  bytes::put<std::int64_t>(out, static_cast<std::int64_t>(metrics_.size()));
  for (const CampaignMetric& m : metrics_) {
    for (const std::string* text : {&m.name, &m.unit, &m.base, &m.column})
      bytes::put_text(out, *text);
    bytes::put<std::int64_t>(out, m.channel);
    bytes::put<std::uint8_t>(out, m.signed_error ? 1 : 0);
  }
  bytes::put_span<std::uint8_t>(out, outcome_);
  bytes::put_span<std::uint8_t>(out, passed_);
  bytes::put_span<std::int64_t>(out, seed_);
  bytes::put_span<double>(out, values_);
  bytes::put_span<double>(out, drawn_);
  bytes::put<std::int64_t>(out, static_cast<std::int64_t>(reasons_.size()));
  for (const auto& [index, reason] : reasons_) {
    bytes::put<std::int64_t>(out, index);
    bytes::put_text(out, reason);
  }
  envelope_.encode(out);
}

CampaignResults CampaignResults::decode(std::string_view in) {
  CampaignResults all;
  while (!in.empty()) {
    bytes::Reader r(in, "campaign results");
    if (r.get<std::int64_t>() != kMagic) r.fail("not campaign results");
    CampaignResults part;
    part.range_.begin = r.get<std::int64_t>();
    part.range_.end = r.get<std::int64_t>();
    const auto vary = r.get<std::int64_t>();
    if (part.range_.size() < 0 || vary < 0 || vary > 1024) r.fail("malformed sizes");
    part.vary_count_ = static_cast<std::size_t>(vary);
    const auto metrics = r.get<std::int64_t>();
    if (metrics < 0 || metrics > 4096) r.fail("malformed metric count");
    for (std::int64_t m = 0; m < metrics; ++m) {
      CampaignMetric metric;
      for (std::string* text : {&metric.name, &metric.unit, &metric.base, &metric.column})
        *text = r.text();
      const auto channel = r.get<std::int64_t>();
      if (channel < -1 || channel > 1024) r.fail("malformed metric channel");
      metric.channel = static_cast<int>(channel);
      metric.signed_error = r.get<std::uint8_t>() != 0;
      part.metrics_.push_back(std::move(metric));
    }
    const auto n = static_cast<std::size_t>(part.range_.size());
    part.outcome_ = r.vector<std::uint8_t>();
    part.passed_ = r.vector<std::uint8_t>();
    part.seed_ = r.vector<std::int64_t>();
    part.values_ = r.vector<double>();
    part.drawn_ = r.vector<double>();
    if (part.outcome_.size() != n || part.passed_.size() != n || part.seed_.size() != n ||
        part.values_.size() != n * part.metrics_.size() ||
        part.drawn_.size() != n * part.vary_count_)
      r.fail("wrong column length");
    for (const std::uint8_t o : part.outcome_)
      if (o > static_cast<std::uint8_t>(RunOutcome::bad_input)) r.fail("malformed outcome");
    const auto reasons = r.get<std::int64_t>();
    if (reasons < 0 || static_cast<std::size_t>(reasons) > n) r.fail("malformed reason count");
    for (std::int64_t k = 0; k < reasons; ++k) {
      const auto index = r.get<std::int64_t>();
      part.reasons_.emplace_back(index, r.text());
    }
    part.envelope_.decode(in);
    all.merge(std::move(part));
  }
  return all;
}

}  // namespace afsmc::io
