// The whole engine in one include.
#pragma once

#include "engine/errors.hpp"
#include "engine/gaussian/condition.hpp"
#include "engine/gaussian/gauss_newton.hpp"
#include "engine/gaussian/gaussian.hpp"
#include "engine/gaussian/mle.hpp"
#include "engine/gaussian/product.hpp"
#include "engine/manifold/euclidean.hpp"
#include "engine/manifold/manifold.hpp"
#include "engine/manifold/product.hpp"
#include "engine/manifold/sphere2.hpp"
#include "engine/manifold/sphere3.hpp"
