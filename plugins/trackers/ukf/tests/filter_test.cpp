#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Cholesky>

#include "pnlidar/trackers/estimators.h"
#include "pnlidar/trackers/motion_model.h"

namespace pnlidar::tracking {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ObservationModels, PolarIsRelativeToTheSensorPose) {
  const auto polar = ObservationModel::polar(0.02, 0.1);
  // The sensor at (1, 0) facing +y sees (1, 1) straight ahead, 1 m away.
  const Measurement z = polar.measure(1, 1, {1, 0, kPi / 2});
  EXPECT_NEAR(z(0), 0.0, 1e-12);
  EXPECT_NEAR(z(1), 1.0, 1e-12);
  // Behind it and to its left: bearing +3/4 pi.
  const Measurement back = polar.measure(0, -1, {1, 0, kPi / 2});
  EXPECT_NEAR(back(0), 3 * kPi / 4, 1e-12);
  EXPECT_NEAR(back(1), std::sqrt(2.0), 1e-12);
  // Two bearings either side of +-pi are 0.08 rad apart, not 6.2.
  const Measurement d = polar.residual({3.1, 5}, {-3.1, 5});
  EXPECT_NEAR(d(0), 6.2 - 2 * kPi, 1e-12);
  const auto cart = ObservationModel::cartesian(0.1, 0.2);
  EXPECT_EQ(cart.measure(3, 4, {10, 10, 1}), Measurement(3, 4));
  EXPECT_EQ(cart.residual({3.1, 5}, {-3.1, 5}), Measurement(6.2, 0));
  EXPECT_DOUBLE_EQ(cart.R(1, 1), 0.04);
}

TEST(ObservationModels, PolarNoiseInWorldCoordinatesGrowsSidewaysWithRange) {
  const auto polar = ObservationModel::polar(0.02, 0.1);
  // A target 10 m ahead along world y (sensor facing anywhere): range noise along y,
  // bearing noise along x, 10 m x 0.02 rad = 0.2 m.
  const Eigen::Matrix2d C = polar.world_covariance(0, 10, {0, 0, 0.7});
  EXPECT_NEAR(C(0, 0), 0.2 * 0.2, 1e-12);
  EXPECT_NEAR(C(1, 1), 0.1 * 0.1, 1e-12);
  EXPECT_NEAR(C(0, 1), 0.0, 1e-12);
}

TEST(MotionModel, ProcessNoiseIsEquation7) {
  const StateCov Q = cv_process_noise(0.1, {1.4, 2.0});
  const double qx = 1.96, qy = 4.0;
  EXPECT_NEAR(Q(0, 0), 1e-4 / 4 * qx, 1e-15);
  EXPECT_NEAR(Q(0, 1), 1e-3 / 2 * qx, 1e-15);
  EXPECT_NEAR(Q(1, 0), 1e-3 / 2 * qx, 1e-15);
  EXPECT_NEAR(Q(1, 1), 1e-2 * qx, 1e-15);
  EXPECT_NEAR(Q(2, 2), 1e-4 / 4 * qy, 1e-15);
  EXPECT_NEAR(Q(2, 3), 1e-3 / 2 * qy, 1e-15);
  EXPECT_NEAR(Q(3, 3), 1e-2 * qy, 1e-15);
  EXPECT_EQ(Q(0, 2), 0.0);
  EXPECT_EQ(Q(1, 3), 0.0);
  State x(1, 2, 3, -1);
  StateCov P = StateCov::Identity();
  cv_predict(x, P, 0.5, {1.4, 1.4});
  EXPECT_EQ(x, State(2, 2, 2.5, -1));
  EXPECT_NEAR(P(0, 0), 1 + 0.25 + 0.0625 / 4 * 1.96, 1e-12);  // 1 + dt^2 + dt^4/4 q
}

StateCov sample_covariance() {
  StateCov A;
  A << 0.3, 0.1, 0.05, 0.0,  //
      0.1, 0.8, 0.0, 0.1,    //
      0.05, 0.0, 0.4, -0.1,  //
      0.0, 0.1, -0.1, 0.9;
  return A * A.transpose() + 0.01 * StateCov::Identity();
}

TEST(Unscented, SigmaPointsOfALinearMapGiveItsExactMoments) {
  const State x(1, -0.5, 2, 0.3);
  const StateCov P = sample_covariance();
  const StateCov F = cv_transition(0.1);
  for (const SigmaPointParams& p : {SigmaPointParams{1, 2, 0}, SigmaPointParams{1, 2, -1}, SigmaPointParams{0.5, 2, 0}}) {
    const UnscentedWeights w(p);
    SigmaPoints chi;
    ASSERT_TRUE(sigma_points(x, P, w, chi));
    double wsum = 0;
    State mean = State::Zero();
    for (int i = 0; i < kSigmaPoints; ++i) {
      mean += w.mean(i) * (F * chi[std::size_t(i)]);
      wsum += w.mean(i);
    }
    EXPECT_NEAR(wsum, 1.0, 1e-12);
    StateCov cov = StateCov::Zero();
    for (int i = 0; i < kSigmaPoints; ++i) {
      const State d = F * chi[std::size_t(i)] - mean;
      cov += w.cov(i) * d * d.transpose();
    }
    EXPECT_LT((mean - F * x).norm(), 1e-12) << "alpha " << p.alpha << " kappa " << p.kappa;
    EXPECT_LT((cov - F * P * F.transpose()).norm(), 1e-12) << "alpha " << p.alpha << " kappa " << p.kappa;
  }
  EXPECT_THROW(UnscentedWeights({1, 2, -4}), std::invalid_argument);
}

TEST(Unscented, WithTheCartesianModelTheUkfIsTheKalmanFilter) {
  const State x(1, -0.5, 2, 0.3);
  const StateCov P = sample_covariance();
  const auto model = ObservationModel::cartesian(0.1, 0.15);
  const MeasurementPrediction u = predict_measurement_ukf(x, P, model, {}, UnscentedWeights{});
  const MeasurementPrediction k = predict_measurement_linear(x, P, model);
  ASSERT_TRUE(u.valid && k.valid);
  EXPECT_LT((u.z - k.z).norm(), 1e-12);
  EXPECT_LT((u.S - k.S).norm(), 1e-12);
  EXPECT_LT((u.K - k.K).norm(), 1e-12);
  EXPECT_NEAR(u.log_det_S, std::log(k.S.determinant()), 1e-12);
  EXPECT_THROW(predict_measurement_linear(x, P, ObservationModel::polar(0.1, 0.1)), std::invalid_argument);
}

TEST(Unscented, PolarPredictionAcrossTheBackOfTheSensor) {
  // A target straight behind the sensor: its sigma points have bearings either side of +-pi.
  // The expected bearing must be +-pi (not 0), and S small, not ~pi^2.
  const State x(-5, 0, 0, 0);
  const StateCov P = State(0.04, 1, 0.04, 1).asDiagonal();
  const auto model = ObservationModel::polar(0.02, 0.1);
  const MeasurementPrediction m = predict_measurement_ukf(x, P, model, {0, 0, 0}, UnscentedWeights{});
  ASSERT_TRUE(m.valid);
  EXPECT_NEAR(std::abs(m.z(0)), kPi, 1e-9);
  EXPECT_NEAR(m.z(1), 5.0, 0.01);
  // Lateral std 0.2 m at 5 m: 0.04 rad; plus 0.02 rad of noise.
  EXPECT_NEAR(m.S(0, 0), 0.04 / 25 + 0.02 * 0.02, 1e-4);
}

TEST(Covariance, RepairOnlyWhatIsBroken) {
  StateCov good = sample_covariance();
  const StateCov before = good;
  EXPECT_FALSE(make_positive_definite(good));
  EXPECT_LT((good - before).norm(), 1e-15);
  StateCov bad = sample_covariance();
  bad(0, 0) = -0.5;  // indefinite
  EXPECT_TRUE(make_positive_definite(bad));
  EXPECT_EQ(Eigen::LLT<StateCov>(bad).info(), Eigen::Success);
  EXPECT_TRUE(bad.isApprox(bad.transpose()));
  StateCov nan = StateCov::Identity();
  nan(1, 1) = std::nan("");
  EXPECT_TRUE(make_positive_definite(nan));
  EXPECT_TRUE(nan.allFinite());
}

// --- a target moving as the model says, measured with known noise ---

struct RunStats {
  double filter_sq = 0, raw_sq = 0;  // squared position errors, summed
  std::size_t n = 0;
  std::vector<double> nees_per_step;  // summed over runs
};

// Wilson-Hilferty approximation of the chi-square quantile with k dof at normal quantile z.
double chi2_quantile(double k, double z) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1 - a + z * std::sqrt(a), 3);
}

RunStats monte_carlo(FilterKind filter, const ObservationModel& model, int runs, int steps) {
  const double dt = 0.1;
  const AccelerationNoise q{0.3, 0.3};  // the truth meanders exactly as the model assumes
  const StateCov P0 = State(0.2 * 0.2, 0.5 * 0.5, 0.2 * 0.2, 0.5 * 0.5).asDiagonal();
  const UnscentedWeights w;
  const SensorPose2 sensor{0, 0, 0.3};
  std::mt19937_64 rng(1234);
  std::normal_distribution<double> n01(0, 1);
  const Eigen::Matrix2d Rsqrt = model.R.llt().matrixL();
  const StateCov Qsqrt = Eigen::LLT<StateCov>(cv_process_noise(dt, q) + 1e-15 * StateCov::Identity()).matrixL();
  const StateCov P0sqrt = Eigen::LLT<StateCov>(P0).matrixL();
  RunStats st;
  st.nees_per_step.assign(std::size_t(steps), 0.0);
  for (int r = 0; r < runs; ++r) {
    State truth(6, 0.8, -4, 0.6);
    State x = truth + P0sqrt * State(n01(rng), n01(rng), n01(rng), n01(rng));
    StateCov P = P0;
    for (int k = 0; k < steps; ++k) {
      truth = cv_transition(dt) * truth + Qsqrt * State(n01(rng), n01(rng), n01(rng), n01(rng));
      cv_predict(x, P, dt, q);
      Measurement z = model.measure(truth, sensor) + Rsqrt * Eigen::Vector2d(n01(rng), n01(rng));
      const MeasurementPrediction m = filter == FilterKind::Kalman ? predict_measurement_linear(x, P, model)
                                                                    : predict_measurement_ukf(x, P, model, sensor, w);
      EXPECT_TRUE(m.valid);
      apply_update(x, P, m, model.residual(z, m.z), filter, model);
      const State e = truth - x;
      st.nees_per_step[std::size_t(k)] += e.dot(P.inverse() * e);
      if (k < 10) continue;  // the filter's own start-up is not what is measured
      // The raw measurement as a world position.
      double rx = z(0), ry = z(1);
      if (model.kind == ObservationKind::Polar) {
        rx = sensor.x + z(1) * std::cos(z(0) + sensor.yaw);
        ry = sensor.y + z(1) * std::sin(z(0) + sensor.yaw);
      }
      st.raw_sq += std::pow(rx - truth(0), 2) + std::pow(ry - truth(2), 2);
      st.filter_sq += e(0) * e(0) + e(2) * e(2);
      ++st.n;
    }
  }
  return st;
}

void expect_consistent(const RunStats& st, int runs) {
  const double filter_rmse = std::sqrt(st.filter_sq / double(st.n));
  const double raw_rmse = std::sqrt(st.raw_sq / double(st.n));
  EXPECT_LT(filter_rmse, 0.8 * raw_rmse) << "filter " << filter_rmse << " m, raw " << raw_rmse << " m";
  // The run-averaged NEES of one step, times the number of runs, is chi2(4 runs) for a
  // consistent filter. The mean over all steps averages such values, so the two-sided
  // 99.9 % interval of one step bounds it too.
  const double dof = 4.0 * runs;
  const double lo = chi2_quantile(dof, -3.2905) / runs, hi = chi2_quantile(dof, 3.2905) / runs;
  double mean = 0;
  std::size_t inside = 0;
  const double lo99 = chi2_quantile(dof, -2.5758) / runs, hi99 = chi2_quantile(dof, 2.5758) / runs;
  for (double s : st.nees_per_step) {
    const double avg = s / runs;
    mean += avg;
    inside += avg >= lo99 && avg <= hi99;
  }
  mean /= double(st.nees_per_step.size());
  EXPECT_GT(mean, lo);
  EXPECT_LT(mean, hi);
  // And step by step: nearly all within their 99 % interval.
  EXPECT_GE(double(inside), 0.9 * double(st.nees_per_step.size())) << "mean NEES " << mean;
}

TEST(Consistency, KalmanCartesianBeatsTheRawMeasurementsAndIsConsistent) {
  const int runs = 50;
  expect_consistent(monte_carlo(FilterKind::Kalman, ObservationModel::cartesian(0.1, 0.1), runs, 100), runs);
}

TEST(Consistency, UkfPolarBeatsTheRawMeasurementsAndIsConsistent) {
  const int runs = 50;
  expect_consistent(monte_carlo(FilterKind::Ukf, ObservationModel::polar(0.02, 0.1), runs, 100), runs);
}

}  // namespace
}  // namespace pnlidar::tracking
