#include "io/best_file.h"

#include <gtest/gtest.h>

#include <string>

#include "gp/params.h"
#include "gp/sexpr.h"
#include "tasks/multiplexer.h"

namespace evoball::io {
namespace {

TEST(BestFileTest, CommentLineThenTheIndividualThatParsesBack) {
  tasks::MultiplexerExperiment experiment{gp::GpParams{}};
  gp::Individual best = gp::ParseSexpr("(ROOT (GE d0 0.5))", *experiment.primitives(), "test");
  best.fitness = 40.0;
  const std::string text = BestFileText(best, *experiment.primitives(), 7);
  const std::size_t newline = text.find('\n');
  ASSERT_NE(newline, std::string::npos);
  EXPECT_EQ(text.substr(0, newline), "; evoball best individual after generation 7: fitness 40");
  const std::string body = text.substr(newline + 1);
  EXPECT_EQ(body.back(), '\n');
  const gp::Individual parsed = gp::ParseSexpr(body, *experiment.primitives(), "best.sexpr");
  EXPECT_EQ(gp::ToSexpr(parsed, *experiment.primitives()),
            gp::ToSexpr(best, *experiment.primitives()));
}

TEST(BestFileTest, LabelAndExtraCommentLinesBeforeTheIndividual) {
  tasks::MultiplexerExperiment experiment{gp::GpParams{}};
  gp::Individual best = gp::ParseSexpr("(ROOT (GE d0 0.5))", *experiment.primitives(), "test");
  best.fitness = 40.0;
  const std::string text =
      BestFileText(best, *experiment.primitives(), 7, "best of run", {"held out: x", "y"});
  EXPECT_EQ(text.substr(0, text.find("(ROOT")),
            "; evoball best individual after generation 7: fitness 40; best of run\n"
            "; held out: x\n; y\n");
  const gp::Individual parsed = gp::ParseSexpr(text, *experiment.primitives(), "best.sexpr");
  EXPECT_EQ(gp::ToSexpr(parsed, *experiment.primitives()),
            gp::ToSexpr(best, *experiment.primitives()));
}

}  // namespace
}  // namespace evoball::io
