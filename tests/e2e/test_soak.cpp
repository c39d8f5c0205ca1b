// Soak test (issue 7, hardening): many short episodes in a row over the three built-in worlds in
// one process, checking that resident memory does not grow from one episode to the next (a leak
// or an ever-growing cache would show up here long before a benchmark sweep ran out of memory).
#define BOOST_TEST_MODULE Soak
#include <malloc.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "hire/episode/Episode.h"

#if defined(__SANITIZE_ADDRESS__)
#define HIRE_SOAK_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HIRE_SOAK_ASAN 1
#endif
#endif

using namespace hire;

namespace
{
    /// Resident set size of this process in MiB (/proc/self/statm, second field, in pages).
    double residentMiB()
    {
        std::ifstream statm("/proc/self/statm");
        long long sizePages = 0, residentPages = 0;
        statm >> sizePages >> residentPages;
        BOOST_REQUIRE(statm);
        return double(residentPages) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
    }

    /// A short episode on a small instance of a built-in world, nothing written.
    episode::EpisodeConfig shortEpisode(const std::string &world, int seed)
    {
        episode::EpisodeConfig c;
        c.world = world;
        c.seed = seed;
        c.pictures = false;
        c.timeLimit = 15;  // simulated seconds: take-off, several map updates and replans
        if (world == "corridor")
            c.worldOptions.size = Vec3(10, 4, 2.5);
        else if (world == "office")
            c.worldOptions.size = Vec3(10, 9, 2.5);
        else
            c.worldOptions.size = Vec3(10, 10, 2.5);  // maze: 2 x 2 cells of 4 m
        return c;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(consecutive_episodes_do_not_grow_resident_memory)
{
    const std::vector<std::string> worlds{"corridor", "office", "maze"};
#ifdef HIRE_SOAK_ASAN
    constexpr int kCycles = 1;  // ASan: each world once as a leak check (LeakSanitizer at
                                // exit); an episode is ~13x slower there (~30 s)
#else
    constexpr int kCycles = 7;  // 21 episodes, about 50 s in Release
#endif
    std::vector<double> rss;  // after each episode
    for (int cycle = 0; cycle < kCycles; ++cycle)
        for (const std::string &world : worlds)
        {
            // The same seed every cycle: each world's episode repeats the same mission, so its
            // peak working set is the same and any growth is memory that outlived an episode.
            const episode::EpisodeResult r = episode::runEpisode(shortEpisode(world, 1));
            const double coverage = r.summary["coverage"].get<double>();
            BOOST_TEST(coverage > 0.0);
            BOOST_TEST(coverage <= 1.0);
            BOOST_TEST(r.summary["collisions_static"].get<int>() == 0);
            malloc_trim(0);  // hand freed pages back so RSS follows live memory, not the cache
            rss.push_back(residentMiB());
            BOOST_TEST_MESSAGE("episode " << rss.size() << " (" << world << "): coverage "
                                          << coverage << ", RSS " << rss.back() << " MiB");
        }
#ifdef HIRE_SOAK_ASAN
    // AddressSanitizer keeps freed memory in its quarantine (up to 256 MiB) and never returns it,
    // so RSS grows by design; LeakSanitizer checks for leaks at exit instead.
    BOOST_TEST_MESSAGE("AddressSanitizer build: RSS growth not asserted (quarantine)");
#else
    // Tolerance: 4 MiB between the end of the warm-up (episodes 4-6) and the end of the run
    // (episodes 19-21), world by world. Measured in Release: under 0.2 MiB of drift (allocator
    // fragmentation that malloc_trim cannot hand back), so 4 MiB leave 20x headroom for other
    // allocators and machines. One leaked episode of the smallest world holds about 3 MiB (its
    // OccupancyMap alone: 100 x 40 x 25 voxels at 0.1 m with a ~25-byte distance-field cell and
    // the dense mirror, plus the octree), so leaking anything like an episode's map would add
    // some 45 MiB over the 15 episodes after the warm-up. Smaller leaks are LeakSanitizer's job
    // (scripts/sanitize runs this test under ASan).
    BOOST_REQUIRE(rss.size() >= 20u);
    constexpr double kToleranceMiB = 4.0;
    constexpr int kWarmupCycles = 2;  // one-off allocations (OMPL, OpenCV, allocator arenas)
    const std::size_t warm = kWarmupCycles * worlds.size();  // RSS index after the warm-up
    for (std::size_t w = 0; w < worlds.size(); ++w)
    {
        const double after = rss[warm - worlds.size() + w], last = rss[rss.size() - 3 + w];
        BOOST_TEST_INFO("world " << worlds[w] << ": RSS " << after << " MiB after the warm-up, "
                                 << last << " MiB after the last episode");
        BOOST_TEST(last - after <= kToleranceMiB);
    }
#endif
}
