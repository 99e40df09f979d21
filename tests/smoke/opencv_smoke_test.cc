// OpenCV is found and linked: draw, encode to PNG, decode, and measure.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace {
TEST(OpenCvSmoke, PngRoundTripAndDistanceTransform) {
  cv::Mat img(50, 50, CV_8U, cv::Scalar(255));
  cv::rectangle(img, cv::Rect(0, 0, 50, 1), cv::Scalar(0), cv::FILLED);
  std::vector<std::uint8_t> png;
  ASSERT_TRUE(cv::imencode(".png", img, png));
  const cv::Mat back = cv::imdecode(png, cv::IMREAD_GRAYSCALE);
  EXPECT_EQ(cv::countNonZero(back != img), 0);
  cv::Mat dist;
  cv::distanceTransform(back, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  EXPECT_NEAR(dist.at<float>(10, 25), 10.0f, 1e-4);
}
}  // namespace
