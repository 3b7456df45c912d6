// The D2D least-squares similarity: exact recovery of a synthetic similarity, the symmetric
// scale under noise, composition and octave folding.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "methods/similarity_fit.hpp"

namespace percept::render {
namespace {

std::vector<Eigen::Vector2d> random_points(std::mt19937& rng, int n, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(320 + u(rng), 240 + u(rng));
  return p;
}

TEST(SimilarityFit, RecoversASyntheticSimilarityTo1e6) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> w(0.1, 5.0);
  for (const Similarity& truth :
       {Similarity{1.0, 0.0, {3.5, -2.25}}, Similarity{1.37, 0.41, {-40, 12}},
        Similarity{0.25, -2.9, {100, 300}}, Similarity{16.0, 3.1, {0, 0}}}) {
    const auto from = random_points(rng, 200, 150);
    std::vector<Eigen::Vector2d> to;
    std::vector<double> weights;
    for (const auto& p : from) {
      to.push_back(truth.apply(p));
      weights.push_back(w(rng));
    }
    const auto fit = fit_similarity(from, to, weights);
    EXPECT_NEAR(fit.scale, truth.scale, 1e-6 * truth.scale);
    EXPECT_NEAR(std::remainder(fit.angle - truth.angle, 2 * M_PI), 0.0, 1e-6);
    EXPECT_NEAR(fit.translation.x(), truth.translation.x(), 1e-6);
    EXPECT_NEAR(fit.translation.y(), truth.translation.y(), 1e-6);
    for (std::size_t i = 0; i < from.size(); ++i)
      EXPECT_LT((fit.apply(from[i]) - to[i]).norm(), 1e-6);
  }
}

TEST(SimilarityFit, SymmetricScaleDoesNotShrinkUnderNoise) {
  // Noise on both point sets: the forward least-squares scale is biased low by the factor
  // var(p) / (var(p) + var(noise)); the symmetric estimate stays within 2 % of the truth.
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 20.0);
  const auto clean = random_points(rng, 4000, 40);
  std::vector<Eigen::Vector2d> from, to;
  const Similarity truth{1.0, 0.2, {5, 5}};
  for (const auto& p : clean) {
    from.push_back(p + Eigen::Vector2d(noise(rng), noise(rng)));
    to.push_back(truth.apply(p) + Eigen::Vector2d(noise(rng), noise(rng)));
  }
  const std::vector<double> weights(from.size(), 1.0);
  const auto fit = fit_similarity(from, to, weights);
  EXPECT_NEAR(fit.scale, 1.0, 0.02);
  // The forward least-squares scale |Σ p·q + i p×q| / Σ|p|², for contrast.
  Eigen::Vector2d cp = Eigen::Vector2d::Zero(), cq = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    cp += from[i] / from.size();
    cq += to[i] / to.size();
  }
  double dot = 0, cross = 0, pp = 0;
  for (std::size_t i = 0; i < from.size(); ++i) {
    const auto p = from[i] - cp, q = to[i] - cq;
    dot += p.dot(q);
    cross += p.x() * q.y() - p.y() * q.x();
    pp += p.squaredNorm();
  }
  EXPECT_LT(std::hypot(dot, cross) / pp, 0.9);
}

TEST(SimilarityFit, RefusesDegenerateSamples) {
  const std::vector<Eigen::Vector2d> one = {{1, 1}}, same = {{2, 2}, {2, 2}};
  EXPECT_THROW(fit_similarity(one, one, {1.0}), std::invalid_argument);
  EXPECT_THROW(fit_similarity(same, same, {1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(fit_similarity(same, same, {0.0, 0.0}), std::invalid_argument);
}

TEST(SimilarityFit, CompositionAndFolding) {
  const Similarity a{2.0, 0.5, {1, 2}}, b{0.75, -1.2, {-3, 4}};
  const Eigen::Vector2d p(5, -7);
  EXPECT_LT((b.after(a).apply(p) - b.apply(a.apply(p))).norm(), 1e-12);
  EXPECT_LT((b.after(a).matrix() - b.matrix() * a.matrix()).norm(), 1e-12);
  for (double s : {1e-6, 0.3, 1.0, 1.999, 2.0, 16.0, 1e6}) {
    const auto f = fold_scale(s);
    EXPECT_NEAR(std::ldexp(std::exp2(f.f), f.k), s, 1e-12 * s);
  }
}

}  // namespace
}  // namespace percept::render
