// SPDX-License-Identifier: BSD-3-Clause
// raster::cullLights against brute force: every light it leaves out of a block must add nothing
// at any fragment of the block, as the pass's shader computes it in float (points through the
// lighting map, normals through its inverse transpose, both equations' gates), over random
// blocks, maps (rotations, non-uniform scales, translations) and lights (directional,
// positional, spots). And it must leave out what is plainly out of reach.
#include "LightCulling.h"
#include "PhongLighting.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include <random>

using namespace phong::raster;

namespace
{
struct Block
{
  std::vector<glm::vec3> Points, Normals;
  std::vector<Triangle> Triangles;
};

/// 64 triangles on a patch of a sphere of radius 1 around `centre`, normals the sphere's.
Block Patch(std::mt19937& rng, const glm::vec3& direction, float spread)
{
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  Block b;
  const glm::vec3 axis = glm::normalize(direction);
  for (int t = 0; t < 64; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const glm::vec3 n = glm::normalize(axis + spread * glm::vec3(u(rng), u(rng), u(rng)));
      b.Points.push_back(n);
      b.Normals.push_back(n * (0.5f + 0.5f * std::abs(u(rng)))); // not unit, as data may be
    }
    const std::uint32_t i = static_cast<std::uint32_t>(3 * t);
    b.Triangles.push_back({ { i, i + 1, i + 2 }, t });
  }
  return b;
}

/// Whether light `l` adds anything at a fragment with weights w of triangle t, in float as the
/// shader evaluates it (either equation's gate).
bool Reaches(const Block& b, const Triangle& t, const float w[3], const phong::Light<float>& l,
  const glm::mat4& toLighting, const glm::mat3& normalMatrix, bool back)
{
  glm::vec3 p(0.f), n(0.f);
  for (int k = 0; k < 3; ++k)
  {
    p += w[k] * b.Points[t.Index[k]];
    n += w[k] * b.Normals[t.Index[k]];
  }
  const glm::vec3 world(toLighting * glm::vec4(p, 1.f));
  glm::vec3 normal = phong::safeNormalize(normalMatrix * n);
  normal = back ? -normal : normal;
  glm::vec3 toLight;
  const float att = phong::incidentLight(l, world, toLight);
  const float NoL = glm::dot(normal, toLight);
  if (l.Color == glm::vec3(0.f))
  {
    return false; // adds zero whatever its gates say
  }
  return (att > 0.f && NoL > 0.f) || att * NoL > 0.f; // shade()'s gate, shadeVTKLights()'s
}
} // namespace

TEST(LightCulling, NoLightLeftOutReachesAnyFragment)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  long long culled = 0, checked = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    const glm::vec3 direction(u(rng), u(rng), u(rng));
    const Block b = Patch(rng, direction, 0.05f + 0.3f * std::abs(u(rng)));
    glm::mat4 toLighting = glm::translate(glm::mat4(1.f), 3.f * glm::vec3(u(rng), u(rng), u(rng)));
    toLighting = glm::rotate(toLighting, 3.f * u(rng), glm::vec3(u(rng), u(rng), 1.f));
    toLighting = glm::scale(toLighting, glm::vec3(1.f + 0.8f * u(rng), 1.f, 1.f + 0.5f * u(rng)));
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(toLighting));
    std::vector<phong::Light<float>> lights(4);
    for (std::size_t i = 0; i < lights.size(); ++i)
    {
      phong::Light<float>& l = lights[i];
      l.Positional = i > 0;
      l.Position = 4.f * glm::vec3(u(rng), u(rng), u(rng));
      l.Direction = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
      l.ConeAngle = i == 3 ? 5.f + 30.f * std::abs(u(rng)) : 180.f;
      l.Exponent = 2;
    }
    const std::vector<ShadingCone> cones =
      buildShadingCones(b.Points.data(), b.Normals.data(), nullptr, b.Triangles);
    LightCullingInput in;
    in.Lights = lights.data();
    in.NumberOfLights = lights.size();
    in.ToLighting = glm::dmat4(toLighting);
    in.TwoSided = trial % 2 == 0;
    std::vector<std::uint32_t> masks;
    cullLights(cones, in, nullptr, masks);
    ASSERT_EQ(masks.size(), 2u);
    for (int side = 0; side < 2; ++side)
    {
      for (std::size_t i = 0; i < lights.size(); ++i)
      {
        if (!(masks[side] >> i & 1u))
        {
          continue;
        }
        ++culled;
        for (const Triangle& t : b.Triangles)
        {
          for (int s = 0; s < 20; ++s) // vertices, edges and the inside
          {
            float w[3] = { std::abs(u(rng)), std::abs(u(rng)), std::abs(u(rng)) };
            if (s < 3)
            {
              w[0] = w[1] = w[2] = 0.f, w[s] = 1.f;
            }
            const float sum = w[0] + w[1] + w[2];
            for (float& x : w)
            {
              x /= sum;
            }
            ++checked;
            ASSERT_FALSE(
              Reaches(b, t, w, lights[i], toLighting, normalMatrix, side == 1 && in.TwoSided))
              << "trial " << trial << ", light " << i << ", side " << side;
          }
        }
      }
    }
  }
  std::printf("%lld (block, side, light) left out, %lld fragments checked\n", culled, checked);
  EXPECT_GT(culled, 100) << "the test must exercise culling";
}

TEST(LightCulling, LeavesOutLightsBehindTheBlockAndSpotsThatMissIt)
{
  std::mt19937 rng(3);
  const Block b = Patch(rng, glm::vec3(0, 0, 1), 0.1f); // a cap facing +z
  const std::vector<ShadingCone> cones =
    buildShadingCones(b.Points.data(), b.Normals.data(), nullptr, b.Triangles);
  std::vector<phong::Light<float>> lights(5);
  lights[0].Positional = false, lights[0].Direction = glm::vec3(0, 0, 1);  // from below: away
  lights[1].Positional = false, lights[1].Direction = glm::vec3(0, 0, -1); // from above: lit
  lights[2].Positional = true, lights[2].Position = glm::vec3(0, 0, -5);   // below: away
  lights[3].Positional = true, lights[3].Position = glm::vec3(0, 0, 5);    // a spot above,
  lights[3].Direction = glm::vec3(1, 0, 0), lights[3].ConeAngle = 10;      // pointing aside
  lights[4].Color = glm::vec3(0.f);                                        // no light at all
  LightCullingInput in;
  in.Lights = lights.data();
  in.NumberOfLights = lights.size();
  in.TwoSided = true;
  std::vector<std::uint32_t> masks;
  ASSERT_TRUE(cullLights(cones, in, nullptr, masks));
  EXPECT_EQ(masks[0], 0b11101u) << "front: 0 and 2 face away, 3 misses, 4 is dark";
  EXPECT_EQ(masks[1], 0b11010u) << "back (−n): 1 faces away, 3 misses, 4 is dark";
  const std::uint8_t skip[1] = { 1 };
  EXPECT_FALSE(cullLights(cones, in, skip, masks)) << "a skipped block is not examined";
  in.ToLighting = glm::scale(glm::dmat4(1.0), glm::dvec3(1000, 1, 1));
  EXPECT_FALSE(cullLights(cones, in, nullptr, masks)) << "too ill-conditioned to decide";
}
