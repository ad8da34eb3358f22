#include "vehicle/photosphere/PairMatcher.hpp"

#include <opencv2/features2d.hpp>
#include <opencv2/flann.hpp>

namespace scorpion::vehicle::photosphere {

void PairMatcher::index(const std::vector<FrameFeatures>& frames) {
  indexes_.clear();
  for (const auto& f : frames) {
    // 6 tables of 12-bit keys, one probe level: the usual LSH set-up for ORB.
    auto m = std::make_shared<cv::FlannBasedMatcher>(
        cv::makePtr<cv::flann::LshIndexParams>(6, 12, 1), cv::makePtr<cv::flann::SearchParams>(32));
    if (f.descriptors.rows >= 2) {
      m->add(std::vector<cv::Mat>{f.descriptors});
      m->train();
    }
    indexes_.push_back(std::move(m));
  }
}

std::vector<std::pair<int, int>> PairMatcher::match(const std::vector<FrameFeatures>& frames, int i,
                                                    int j) const {
  std::vector<std::pair<int, int>> out;
  const auto& query = frames[static_cast<std::size_t>(i)];
  const auto& train = frames[static_cast<std::size_t>(j)];
  if (query.descriptors.rows < 2 || train.descriptors.rows < 2 ||
      static_cast<std::size_t>(j) >= indexes_.size()) {
    return out;
  }
  std::vector<std::vector<cv::DMatch>> knn;
  try {
    indexes_[static_cast<std::size_t>(j)]->knnMatch(query.descriptors, knn, 2);
  } catch (const cv::Exception&) {
    return out;  // an index FLANN cannot search (too few distinct descriptors): no matches
  }
  // The best query per train feature.
  std::vector<int> best_query(static_cast<std::size_t>(train.descriptors.rows), -1);
  std::vector<float> best_distance(static_cast<std::size_t>(train.descriptors.rows), 1e30F);
  for (const auto& k : knn) {
    if (k.size() < 2) continue;  // LSH may find a single neighbour: no ratio, no match
    if (k[0].distance >= static_cast<float>(ratio_) * k[1].distance) continue;
    const auto t = static_cast<std::size_t>(k[0].trainIdx);
    if (k[0].distance < best_distance[t]) {
      best_distance[t] = k[0].distance;
      best_query[t] = k[0].queryIdx;
    }
  }
  for (std::size_t t = 0; t < best_query.size(); ++t) {
    if (best_query[t] >= 0) out.emplace_back(best_query[t], static_cast<int>(t));
  }
  return out;
}

}  // namespace scorpion::vehicle::photosphere
