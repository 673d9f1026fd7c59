// `charcoal sweep --vary` takes every look parameter the other commands have a flag for (issue 28: a trial
// found it refusing --exposure): each float and vector field of charcoal::Params from its minimum to its
// maximum, each choice's names, and the seed, each value set on the Params it draws (the extremes of two
// fields together may be refused, as on any command line: black-point above white-point, say).
#include "tools/charcoal/sweep_axis.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace charcoal::tools {
namespace {

TEST(SweepAxes, EveryFieldSweepsFromItsMinimumToItsMaximum) {
    ASSERT_FALSE(paramFields().empty());
    for (const ParamField& field : paramFields()) {
        for (int component = 0; component < field.components; ++component) {
            std::string name = field.name;
            if (field.components > 1) name += std::string(".") + "xyz"[component];
            char text[128];
            std::snprintf(text, sizeof text, "%s=%.9g..%.9g:2", name.c_str(), double(field.min),
                          double(field.max));
            SCOPED_TRACE(text);
            const SweepAxis axis = parseSweepAxis(text);
            ASSERT_EQ(axis.values.size(), 2u);
            Params first, last;
            axis.values[0](first);
            axis.values[1](last);
            EXPECT_FLOAT_EQ(field.get(first)[component], field.min);
            EXPECT_FLOAT_EQ(field.get(last)[component], field.max);
        }
    }
}

TEST(SweepAxes, TheTrialsExposureSweeps) {
    const SweepAxis axis = parseSweepAxis("exposure=-1..1:3");
    ASSERT_EQ(axis.values.size(), 3u);
    Params middle;
    middle.exposure = 5.0f;
    axis.values[1](middle);
    EXPECT_FLOAT_EQ(middle.exposure, 0.0f);
}

TEST(SweepAxes, EveryChoiceAndTheSeedSweep) {
    for (const ParamChoice& choice : paramChoices()) {
        SCOPED_TRACE(choice.name);
        const SweepAxis axis = parseSweepAxis(std::string(choice.name) + "=all");
        ASSERT_EQ(axis.values.size(), choice.values.size());
        for (size_t i = 0; i < axis.values.size(); ++i) {
            Params params;
            axis.values[i](params);
            EXPECT_EQ(choice.get(params), uint32_t(i));
        }
    }
    const SweepAxis seeds = parseSweepAxis("seed=3..5");
    ASSERT_EQ(seeds.values.size(), 3u);
    Params params;
    seeds.values[2](params);
    EXPECT_EQ(params.seed, 5u);
}

} // namespace
} // namespace charcoal::tools
