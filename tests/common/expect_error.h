// Test helper: expect a strata::Error naming where it happened and what was wrong.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "src/common/error.h"

namespace strata::test {

/// Runs `call`, expecting a strata::Error at `where` whose message contains `field`.
template <class Call>
void ExpectError(Call call, const std::string& where, const std::string& field) {
    try {
        call();
        ADD_FAILURE() << "no error for " << where << " (" << field << ")";
    } catch (const Error& e) {
        EXPECT_EQ(e.where(), where);
        EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
}

}  // namespace strata::test
