#include "fp/evaluation/bag_of_words.h"

#include <cmath>
#include <limits>
#include <memory>

#include "fp/common/error.h"

namespace fp {

cv::Mat BagOfWordsModel::Stack(const std::vector<const cv::Mat*>& places) {
  cv::Mat all;
  for (const cv::Mat* p : places) {
    if (!p->empty()) all.push_back(*p);
  }
  if (all.empty()) throw Error("bag of words: no training descriptors");
  return all;
}

BagOfWordsModel::BagOfWordsModel(const std::vector<const cv::Mat*>& places,
                                 const BagOfWordsOptions& options)
    : options_(options), vocabulary_(Stack(places), options.vocabulary) {
  // idf_w = log(N / N_w): N training places with descriptors, N_w of them with word w.
  std::vector<int> places_with(static_cast<std::size_t>(vocabulary_.Words()), 0);
  int n = 0;
  for (const cv::Mat* p : places) {
    if (p->empty()) continue;
    ++n;
    std::vector<char> seen(places_with.size(), 0);
    for (int w : vocabulary_.WordsOf(*p)) seen[static_cast<std::size_t>(w)] = 1;
    for (std::size_t w = 0; w < seen.size(); ++w) places_with[w] += seen[w];
  }
  idf_.resize(places_with.size());
  for (std::size_t w = 0; w < idf_.size(); ++w)
    idf_[w] = places_with[w] > 0 ? std::log(static_cast<double>(n) / places_with[w]) : 0.0;
}

std::vector<float> BagOfWordsModel::Vector(const cv::Mat& descriptors) const {
  if (descriptors.empty()) return {};
  std::vector<double> v(idf_.size(), 0.0);
  const std::vector<int> words = vocabulary_.WordsOf(descriptors);
  const double tf = 1.0 / static_cast<double>(words.size());
  for (int w : words) v[static_cast<std::size_t>(w)] += tf * idf_[static_cast<std::size_t>(w)];
  double norm = 0.0;
  for (double x : v) norm += options_.score == BagOfWordsScore::kL1 ? std::abs(x) : x * x;
  if (options_.score == BagOfWordsScore::kCosine) norm = std::sqrt(norm);
  std::vector<float> out(v.size(), 0.0f);
  // All its words in every training place (idf 0): a zero vector, as far from all as can be.
  if (norm > 0.0) {
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = static_cast<float>(v[i] / norm);
  }
  return out;
}

double BagOfWordsModel::Cost(const std::vector<float>& a, const std::vector<float>& b) const {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  if (a.size() != b.size()) throw Error("bag of words: vectors of different vocabularies");
  double s = 0.0;
  if (options_.score == BagOfWordsScore::kL1) {
    for (std::size_t i = 0; i < a.size(); ++i) s += std::abs(static_cast<double>(a[i]) - b[i]);
    return 0.5 * s;
  }
  for (std::size_t i = 0; i < a.size(); ++i) s += static_cast<double>(a[i]) * b[i];
  return 1.0 - s;
}

namespace {

std::vector<cv::Mat> AsFloat(const std::vector<cv::Mat>& places) {
  std::vector<cv::Mat> out(places.size());
  for (std::size_t i = 0; i < places.size(); ++i) {
    if (!places[i].empty()) places[i].convertTo(out[i], CV_32F);
  }
  return out;
}

// The costs of one query against every reference under a model trained on the references but
// `held` (-1: none); the held-out one is scored +inf (it is no reference for the query).
QueryScores Score(const std::vector<cv::Mat>& references, const cv::Mat& query, int held,
                  const BagOfWordsModel& model) {
  QueryScores s;
  const std::vector<float> q = model.Vector(query);
  for (std::size_t r = 0; r < references.size(); ++r) {
    s.costs.push_back(static_cast<int>(r) == held ? std::numeric_limits<double>::infinity()
                                                  : model.Cost(model.Vector(references[r]), q));
  }
  return s;
}

}  // namespace

Ranker BagOfWordsRanker(const std::vector<cv::Mat>& references, const std::vector<cv::Mat>& queries,
                        const std::vector<int>& held_out, const BagOfWordsOptions& options) {
  struct State {
    std::vector<cv::Mat> references, queries;
    std::vector<int> held_out;
    BagOfWordsOptions options;
    std::unique_ptr<BagOfWordsModel> shared;  // the model of all references
  };
  auto state = std::make_shared<State>(
      State{AsFloat(references), AsFloat(queries), held_out, options, nullptr});
  return [state](std::size_t q) {
    const int held = state->held_out.empty() ? -1 : state->held_out[q];
    const auto training = [&] {
      std::vector<const cv::Mat*> places;
      for (std::size_t r = 0; r < state->references.size(); ++r) {
        if (static_cast<int>(r) != held) places.push_back(&state->references[r]);
      }
      return places;
    };
    if (held < 0) {
      if (!state->shared)
        state->shared = std::make_unique<BagOfWordsModel>(training(), state->options);
      return Score(state->references, state->queries[q], held, *state->shared);
    }
    const BagOfWordsModel model(training(), state->options);
    return Score(state->references, state->queries[q], held, model);
  };
}

}  // namespace fp
