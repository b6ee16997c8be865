// Everything of the library in one include: segment-level solvers and scenes.
#pragma once

#include "hairline/basis.hpp"
#include "hairline/bernstein.hpp"
#include "hairline/bvh.hpp"
#include "hairline/disc.hpp"
#include "hairline/intervals.hpp"
#include "hairline/parallel.hpp"
#include "hairline/predicates.hpp"
#include "hairline/ray_frame.hpp"
#include "hairline/round.hpp"
#include "hairline/sampling.hpp"
#include "hairline/scene.hpp"
#include "hairline/segment.hpp"
#include "hairline/vec.hpp"
