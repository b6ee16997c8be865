// Uses the installed headers: one hit on a straight hair, exit status 0 if it is where expected.
#include <hairline/hairline.hpp>

#include <cmath>
#include <cstdio>

int main() {
    using namespace hairline;
    const Segment s{{Vec3{-1, 0, 0}, Vec3{-1.0 / 3, 0, 0}, Vec3{1.0 / 3, 0, 0}, Vec3{1, 0, 0}}, {0.1, 0.1, 0.1, 0.1}};
    const Ray r{{0.2, 0, 5}, {0, 0, -1}};
    const auto h = round::first_hit(s, r);
    const bool ok = h && std::fabs(h->t - 4.9) < 1e-9;
    std::printf("find_package(hairline) consumer: %s\n", ok ? "ok" : "wrong hit");
    return ok ? 0 : 1;
}
