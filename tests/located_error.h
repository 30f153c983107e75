#pragma once

#include <string>

#include <gtest/gtest.h>

#include "deltaseek/error.h"

namespace deltaseek::test {

// Expects `load(path)` to throw InputError "PATH:LINE: ..." whose text holds `says`;
// `name` labels the case in failure messages.
template <typename Load>
void expect_located_error(const std::string& name, Load load, const std::string& path,
                          int line, const std::string& says) {
    try {
        load(path);
        ADD_FAILURE() << name << ": accepted";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind(path + ":" + std::to_string(line) + ": ", 0), 0u)
            << name << ": " << what;
        EXPECT_NE(what.find(says), std::string::npos) << name << ": " << what;
    }
}

}  // namespace deltaseek::test
