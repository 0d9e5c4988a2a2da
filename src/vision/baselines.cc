#include "vision/baselines.h"

#include <chrono>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include "core/error.h"
#include "core/statistics.h"

namespace evoball::vision {
namespace {

cv::Mat Rows(const std::vector<float>& data, int features) {
  const int n = features > 0 ? static_cast<int>(data.size()) / features : 0;
  return cv::Mat(n, features, CV_32F, const_cast<float*>(data.data())).clone();
}

// Predictions of a trained model for every row (classification: the class; regression: value).
std::vector<double> Predict(const cv::Ptr<cv::ml::StatModel>& model, const cv::Mat& x,
                            bool mlp_classify) {
  cv::Mat out;
  model->predict(x, out);
  std::vector<double> y(static_cast<std::size_t>(x.rows));
  for (int i = 0; i < x.rows; ++i) {
    if (mlp_classify)
      y[static_cast<std::size_t>(i)] = out.at<float>(i, 1) > out.at<float>(i, 0) ? 1.0 : 0.0;
    else
      y[static_cast<std::size_t>(i)] = out.at<float>(i, 0);
  }
  return y;
}

double Score(const std::vector<double>& predicted, const std::vector<double>& target,
             bool classify) {
  if (!classify) return SpearmanRho(predicted, target);
  if (target.empty()) return 0.0;
  int correct = 0;
  for (std::size_t i = 0; i < target.size(); ++i)
    correct += (predicted[i] > 0.5) == (target[i] > 0.5) ? 1 : 0;
  return static_cast<double>(correct) / static_cast<double>(target.size());
}

}  // namespace

std::vector<BaselineResult> RunBaselines(const BaselineData& data, bool classify,
                                         std::uint64_t seed) {
  EVOBALL_CHECK(data.features > 0, "baselines need features");
  const cv::Mat xt = Rows(data.train, data.features);
  const cv::Mat xv = Rows(data.validation, data.features);
  cv::Mat yt_class(xt.rows, 1, CV_32S), yt_real(xt.rows, 1, CV_32F), yt_onehot(xt.rows, 2, CV_32F);
  for (int i = 0; i < xt.rows; ++i) {
    const double y = data.train_y[static_cast<std::size_t>(i)];
    yt_class.at<int>(i, 0) = y > 0.5 ? 1 : 0;
    yt_real.at<float>(i, 0) = static_cast<float>(y);
    yt_onehot.at<float>(i, 0) = y > 0.5 ? 0.0f : 1.0f;
    yt_onehot.at<float>(i, 1) = y > 0.5 ? 1.0f : 0.0f;
  }
  const cv::Mat& yt = classify ? yt_class : yt_real;

  std::vector<BaselineResult> results;
  auto run = [&](const std::string& name, const cv::Ptr<cv::ml::StatModel>& model,
                 const cv::Mat& targets, bool mlp) {
    cv::theRNG().state = seed * 0x9e3779b97f4a7c15ULL + 1;
    const auto t0 = std::chrono::steady_clock::now();
    model->train(cv::ml::TrainData::create(xt, cv::ml::ROW_SAMPLE, targets));
    BaselineResult r;
    r.method = name;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.train_score = Score(Predict(model, xt, mlp && classify), data.train_y, classify);
    r.validation_score = Score(Predict(model, xv, mlp && classify), data.validation_y, classify);
    for (std::size_t k = 0; k < data.extra.size(); ++k)
      r.extra_scores.push_back(
          Score(Predict(model, Rows(data.extra[k], data.features), mlp && classify),
                data.extra_y[k], classify));
    results.push_back(r);
  };

  // A C4.5-like single tree (the thesis's comparison), pruned by depth and leaf size.
  auto tree = cv::ml::DTrees::create();
  tree->setMaxDepth(12);
  tree->setMinSampleCount(5);
  tree->setCVFolds(0);
  tree->setUseSurrogates(false);
  tree->setMaxCategories(2);
  run("decision_tree", tree, yt, false);

  auto forest = cv::ml::RTrees::create();
  forest->setMaxDepth(16);
  forest->setMinSampleCount(2);
  forest->setCalculateVarImportance(false);
  forest->setActiveVarCount(0);
  forest->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, 100, 0.0));
  run("random_forest", forest, yt, false);

  auto mlp = cv::ml::ANN_MLP::create();
  const cv::Mat layers = (cv::Mat_<int>(3, 1) << data.features, 24, classify ? 2 : 1);
  mlp->setLayerSizes(layers);
  mlp->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM, 1.0, 1.0);
  mlp->setTrainMethod(cv::ml::ANN_MLP::RPROP);
  mlp->setTermCriteria(
      cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 300, 1e-4));
  run("mlp", mlp, classify ? yt_onehot : yt_real, true);

  auto svm = cv::ml::SVM::create();
  svm->setType(classify ? cv::ml::SVM::C_SVC : cv::ml::SVM::EPS_SVR);
  svm->setKernel(cv::ml::SVM::RBF);
  svm->setC(10.0);
  svm->setGamma(1.0 / data.features);
  if (!classify) svm->setP(0.02);
  svm->setTermCriteria(
      cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 20000, 1e-4));
  run("svm", svm, yt, false);
  return results;
}

}  // namespace evoball::vision
