// The texels prepare() stages (textures/staged_texels.h): a buffer a frame in flight may still copy out of
// outlives newer ones, and goes once its slot has been recorded again (the caller's rule: a slot is
// recorded again only when the GPU has finished its previous recording).
#include "gpu_test.h"
#include "textures/staged_texels.h"

namespace charcoal::testing {
namespace {

class TexelStagingTest : public GpuTest {};

TEST_F(TexelStagingTest, ABufferAFrameInFlightCopiesFromOutlivesNewerOnes) {
    const core::Device& d = device().device;
    textures::TexelCache cache;
    textures::TexelStaging staging;
    const textures::TextureNeeds needs{false, true, PaperPattern::Wove}; // the coherent grain's
    const float alpha = 1.6f;
    auto stage = [&](uint32_t seed) { staging.stage(d, seed, alpha, needs, cache.get(seed, alpha, needs)); };
    stage(1);
    staging.beginRecord(0);
    ASSERT_NE(staging.copyFrom(0, 1, alpha, needs), nullptr) << "seed 1 was staged";
    EXPECT_EQ(staging.copyFrom(0, 9, alpha, needs), nullptr) << "seed 9 was not";
    // Five newer ones: one past the four kept.
    for (uint32_t seed = 2; seed <= 6; ++seed)
        stage(seed);
    EXPECT_TRUE(staging.has(1, alpha, needs)) << "destroyed while slot 0's frame may still copy out of it";
    EXPECT_FALSE(staging.has(2, alpha, needs)) << "the oldest that no frame in flight copies from goes";
    for (uint32_t seed = 3; seed <= 6; ++seed)
        EXPECT_TRUE(staging.has(seed, alpha, needs)) << seed;
    // Slot 0 recorded again: its previous frame is finished, and seed 1's buffer goes with the next stage.
    staging.beginRecord(0);
    stage(7);
    EXPECT_FALSE(staging.has(1, alpha, needs)) << "kept past its frame";
    EXPECT_TRUE(staging.has(7, alpha, needs));
    staging.destroy(d);
}

} // namespace
} // namespace charcoal::testing
