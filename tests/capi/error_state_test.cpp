// The error half of contour.h: status codes keep their published values and
// names, and ct_last_error() belongs to the calling thread.
#include "contour.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <thread>

namespace {

TEST(ErrorState, StatusCodesKeepTheirPublishedValues)
{
    // Programs compiled against older headers hold these numbers: they never change.
    EXPECT_EQ(CT_OK, 0);
    EXPECT_EQ(CT_EINVAL, -1);
    EXPECT_EQ(CT_ENOMEM, -2);
    EXPECT_EQ(CT_EIO, -3);
    EXPECT_EQ(CT_EPARSE, -4);
    EXPECT_EQ(CT_EUNSUPPORTED, -5);
    EXPECT_EQ(CT_ENUMERICAL, -6);
    EXPECT_EQ(CT_EDEGENERATE, -7);
    EXPECT_EQ(CT_ECANCELLED, -8);
    EXPECT_EQ(CT_ENOTFOUND, -9);
    EXPECT_EQ(CT_EINTERNAL, -10);
    EXPECT_EQ(CT_EDEVICE, -11);
    // Each has its own name; anything else is "unknown status".
    std::set<std::string> names;
    for (int code = CT_OK; code >= CT_EDEVICE; --code) {
        ASSERT_NE(ct_status_name(code), nullptr);
        EXPECT_STRNE(ct_status_name(code), "unknown status") << code;
        names.insert(ct_status_name(code));
    }
    EXPECT_EQ(names.size(), 12u);
    EXPECT_STREQ(ct_status_name(CT_EDEVICE - 1), "unknown status");
    EXPECT_STREQ(ct_status_name(1), "unknown status");
}

TEST(ErrorState, LastErrorBelongsToTheCallingThread)
{
    ASSERT_EQ(ct_model_options_init(nullptr), CT_EINVAL);
    const std::string mine = ct_last_error();
    ASSERT_NE(mine, "");

    std::string seen_first;
    int seen_first_code = -100;
    std::string seen_after;
    int seen_after_code = -100;
    std::thread other([&] {
        // A fresh thread has no error yet, whatever the others did.
        seen_first = ct_last_error();
        seen_first_code = ct_last_error_code();
        ct_model* model = nullptr;
        ASSERT_EQ(ct_model_create(nullptr, &model), CT_OK);
        seen_after_code = ct_model_remove_polyline(model, 7);
        seen_after = ct_last_error();
        ct_model_free(model);
    });
    other.join();
    EXPECT_EQ(seen_first, "");
    EXPECT_EQ(seen_first_code, CT_OK);
    EXPECT_EQ(seen_after_code, CT_ENOTFOUND);
    EXPECT_NE(seen_after.find('7'), std::string::npos) << seen_after;
    // This thread's error is still its own.
    EXPECT_EQ(ct_last_error(), mine);
    EXPECT_EQ(ct_last_error_code(), CT_EINVAL);
    // A successful call clears it.
    ct_model_options options;
    ASSERT_EQ(ct_model_options_init(&options), CT_OK);
    EXPECT_STREQ(ct_last_error(), "");
    EXPECT_EQ(ct_last_error_code(), CT_OK);
}

}  // namespace
