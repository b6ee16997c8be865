// Everything of the segment-level library in one include.
#pragma once

#include "hairline/basis.hpp"
#include "hairline/bernstein.hpp"
#include "hairline/disc.hpp"
#include "hairline/intervals.hpp"
#include "hairline/ray_frame.hpp"
#include "hairline/round.hpp"
#include "hairline/sampling.hpp"
#include "hairline/segment.hpp"
#include "hairline/vec.hpp"
