// The cross-validation design of Sec. IV: 12 of the 18 demonstrations (2 per location), all
// C(12, 8) = 495 splits, disjoint training and validation sets; and the run on the data set.
#include <algorithm>
#include <catch2/catch.hpp>
#include <set>

#include "engine/bimanual/crossval.hpp"
#include "engine/bimanual/pouring_csv.hpp"
#include "engine/bimanual/pouring_generator.hpp"

using namespace riemlab;
using namespace riemlab::bimanual;

TEST_CASE("binomial coefficients", "[bimanual][crossval]") {
  CHECK(binomial(12, 8) == 495);
  CHECK(binomial(12, 4) == 495);
  CHECK(binomial(5, 0) == 1);
  CHECK(binomial(5, 5) == 1);
  CHECK(binomial(30, 15) == 155117520);
  CHECK_THROWS_AS(binomial(4, 5), DataError);
  CHECK_THROWS_AS(binomial(200, 100), DataError);  // about 9e58
}

TEST_CASE("495 splits of 12 demonstrations into 8 + 4, each once, disjoint",
          "[bimanual][crossval]") {
  const std::vector<Split> splits = enumerate_splits(12, 8);
  REQUIRE(splits.size() == 495);
  std::set<std::vector<int>> seen;
  for (const Split& s : splits) {
    REQUIRE(s.training.size() == 8);
    REQUIRE(s.validation.size() == 4);
    CHECK(std::is_sorted(s.training.begin(), s.training.end()));
    CHECK(std::is_sorted(s.validation.begin(), s.validation.end()));
    std::set<int> all(s.training.begin(), s.training.end());
    for (int v : s.validation) CHECK(all.insert(v).second);  // disjoint
    CHECK(all.size() == 12);
    CHECK(*all.begin() == 0);
    CHECK(*all.rbegin() == 11);
    CHECK(seen.insert(s.training).second);  // every split once
  }
  CHECK(splits.front().training == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7});
  CHECK(splits.back().training == std::vector<int>{4, 5, 6, 7, 8, 9, 10, 11});
  CHECK_THROWS_AS(enumerate_splits(12, 12), DataError);
  CHECK_THROWS_AS(enumerate_splits(12, 0), DataError);
}

TEST_CASE("the cross-validation takes the first 2 demonstrations at each of the 6 locations",
          "[bimanual][crossval]") {
  const auto all = read_pouring_csv(bundled_pouring_csv_path());
  const auto selected = select_crossval_demonstrations(all, 2);
  REQUIRE(selected.size() == 12);
  for (std::size_t i = 0; i < selected.size(); ++i) {
    CHECK(selected[i].location == static_cast<int>(i / 2));
    // Generated ids are 3 * location + repetition: repetitions 0 and 1.
    CHECK(selected[i].id == 3 * static_cast<int>(i / 2) + static_cast<int>(i % 2));
  }
  CHECK_THROWS_AS(select_crossval_demonstrations(all, 4), DataError);
}

TEST_CASE("the cross-validation on the data set: 495 disjoint splits, thread-independent",
          "[bimanual][crossval][slow]") {
  const auto all = read_pouring_csv(bundled_pouring_csv_path());
  CrossvalOptions options;
  options.threads = 2;
  const CrossvalResult result = run_crossval(all, options);
  REQUIRE(result.splits.size() == 495);
  CHECK(result.box.count == 495);
  const std::set<int> selected(result.demonstration_ids.begin(), result.demonstration_ids.end());
  REQUIRE(selected.size() == 12);

  std::vector<double> disjoint, shared;
  for (const SplitResult& s : result.splits) {
    REQUIRE(s.training_ids.size() == 8);
    REQUIRE(s.validation_ids.size() == 4);
    std::set<int> ids(s.training_ids.begin(), s.training_ids.end());
    for (int v : s.validation_ids) CHECK(ids.insert(v).second);
    CHECK(ids == selected);
    CHECK(s.validation_samples == 400);
    CHECK(std::isfinite(s.error));
    CHECK(s.error > 0.0);
    // With transport, conditioning on B reaches its fixed point in one step; the second
    // confirms it (docs/conventions.md).
    CHECK(s.max_condition_iterations <= 3);
    (s.disjoint_locations ? disjoint : shared).push_back(s.error);
  }
  // Validation locations absent from training: both demonstrations of 2 of the 6 locations.
  CHECK(disjoint.size() == 15);
  // Those splits generalise worse (Sec. IV): their median error is above the others'.
  CHECK(box_statistics(disjoint).median > box_statistics(shared).median);

  options.threads = 1;
  const CrossvalResult single = run_crossval(all, options);
  CHECK(single.errors() == result.errors());
}

TEST_CASE("a cross-validation error is rethrown naming the split", "[bimanual][crossval]") {
  // Every pose identical: the MLE covariance is singular (no regularization).
  PouringGeneratorOptions generator;
  generator.demonstrations_per_location = 2;
  generator.samples_per_demonstration = 3;
  auto demos = generate_pouring_demonstrations(generator);
  for (auto& d : demos)
    for (auto& p : d.poses) p = demos[0].poses[0];
  try {
    run_crossval(demos, {});
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("cross-validation split 0") != std::string::npos);
    CHECK(std::string(e.what()).find("singular") != std::string::npos);
  }
}
