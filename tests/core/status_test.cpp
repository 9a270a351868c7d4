#include "contour/status.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace contour {
namespace {

Result<int> parse_positive(int value)
{
    if (value <= 0) return Status::error(Errc::invalid_argument, "not positive: " + std::to_string(value));
    return value;
}

Result<int> doubled(int value)
{
    CT_ASSIGN_OR_RETURN(const int checked, parse_positive(value));
    return 2 * checked;
}

Status check_both(int a, int b)
{
    CT_RETURN_IF_ERROR(parse_positive(a).status());
    CT_RETURN_IF_ERROR(parse_positive(b).status());
    return Status::success();
}

TEST(Status, DefaultIsOk)
{
    const Status status;
    EXPECT_TRUE(status.ok());
    EXPECT_EQ(status.code(), Errc::ok);
    EXPECT_EQ(status.to_string(), "ok");
}

TEST(Status, ErrorCarriesCodeAndMessage)
{
    const Status status = Status::error(Errc::parse, "P.csv:3: expected 4 fields");
    EXPECT_FALSE(status.ok());
    EXPECT_EQ(status.code(), Errc::parse);
    EXPECT_EQ(status.to_string(), "parse error: P.csv:3: expected 4 fields");
}

TEST(Status, ContextIsPrefixedAndCodeKept)
{
    const Status status = Status::error(Errc::io, "no such file").with_context("reading pins");
    EXPECT_EQ(status.code(), Errc::io);
    EXPECT_EQ(status.message(), "reading pins: no such file");
    EXPECT_TRUE(Status::success().with_context("anything").ok());
}

TEST(Result, ValueAndErrorPropagate)
{
    const Result<int> good = doubled(21);
    ASSERT_TRUE(good.ok());
    EXPECT_EQ(*good, 42);

    const Result<int> bad = doubled(-1);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.status().code(), Errc::invalid_argument);
    EXPECT_EQ(bad.status().message(), "not positive: -1");
}

TEST(Result, ReturnIfErrorStopsAtFirstFailure)
{
    EXPECT_TRUE(check_both(1, 2).ok());
    EXPECT_EQ(check_both(1, -2).message(), "not positive: -2");
    EXPECT_EQ(check_both(-1, -2).message(), "not positive: -1");
}

TEST(Result, HoldsMoveOnlyTypes)
{
    Result<std::unique_ptr<int>> result = std::make_unique<int>(7);
    ASSERT_TRUE(result.ok());
    std::unique_ptr<int> owned = std::move(result).value();
    EXPECT_EQ(*owned, 7);
}

TEST(Errc, EveryCodeHasAName)
{
    for (int code = 0; code >= static_cast<int>(Errc::device); --code)
        EXPECT_STRNE(errc_name(static_cast<Errc>(code)), "unknown error") << code;
}

}  // namespace
}  // namespace contour
