#define BOOST_TEST_MODULE PlannerVariant
#include <boost/test/unit_test.hpp>

#include "hire/core/Types.h"
#include "hire/episode/BenchmarkSweep.h"
#include "hire/episode/ConfigFile.h"
#include "hire/episode/PlannerVariant.h"

using namespace hire::episode;

BOOST_AUTO_TEST_CASE(a_variant_is_a_base_and_its_overrides_in_the_order_written)
{
    const PlannerVariant plain = PlannerVariant::parse("tour");
    BOOST_TEST(plain.base == "tour");
    BOOST_TEST(plain.params.empty());
    BOOST_TEST(plain.label() == "tour");
    BOOST_TEST(plain.tag() == "tour");

    const PlannerVariant v = PlannerVariant::parse("hire[tour_order=0, alpha = 0.6]");
    BOOST_TEST(v.base == "hire");
    BOOST_REQUIRE(v.params.size() == 2u);
    BOOST_TEST(v.params[0].first == "tour_order");
    BOOST_TEST(v.params[0].second == "0");
    BOOST_TEST(v.params[1].first == "alpha");
    BOOST_TEST(v.params[1].second == "0.6");
    BOOST_TEST(v.label() == "hire[tour_order=0,alpha=0.6]");  // spaces dropped
    BOOST_TEST(v.tag() == "hire.tour_order-0.alpha-0.6");
    BOOST_TEST(PlannerVariant::parse("hire[min_path_time=1e-3]").tag() ==
               "hire.min_path_time-1e-3");
}

BOOST_AUTO_TEST_CASE(malformed_variants_are_refused_naming_the_spec)
{
    for (const char *bad :
         {"", "[alpha=1]", "hyre", "hyre[alpha=1]", "hire[]", "hire[alpha]", "hire[=1]",
          "hire[alpha=]", "hire[alpha=1", "hire[alpha=1]x", "hire[a=[1]]", "hire[alpha=1,alpha=2]"})
    {
        BOOST_TEST_CONTEXT(bad)
        {
            try
            {
                PlannerVariant::parse(bad);
                BOOST_ERROR("accepted");
            }
            catch (const hire::InvalidInput &e)
            {
                BOOST_TEST(std::string(e.what()).find(std::string("'") + bad) != std::string::npos);
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(lists_split_at_commas_outside_brackets)
{
    const std::vector<std::string> want{"hire", "hire[tour_order=0,alpha=0.6]", "tour"};
    BOOST_TEST(splitPlannerList("hire,hire[tour_order=0,alpha=0.6],tour") == want);
    BOOST_TEST(splitPlannerList(" hire , hire[tour_order=0,alpha=0.6] ,, tour,") == want);
    BOOST_TEST(splitPlannerList("").empty());
}

BOOST_AUTO_TEST_CASE(variants_are_sweep_rows_of_their_own)
{
    SweepParams sp;
    sp.worlds = {"corridor"};
    sp.planners = {"hire", "hire[tour_order=0]"};
    sp.runs = 1;
    const std::vector<EpisodeSpec> all = enumerateEpisodes(sp);
    BOOST_REQUIRE(all.size() == 2u);
    BOOST_TEST(all[1].planner == "hire[tour_order=0]");
    BOOST_TEST(all[1].relativeDir() == "episodes/corridor/hire.tour_order-0/seed_1");
    const std::vector<std::string> cmd = exploreCommand("hire_explore", sp, all[1], "d");
    BOOST_TEST(cmd[3] == "--planner");
    BOOST_TEST(cmd[4] == "hire[tour_order=0]");  // hire_explore parses the variant itself

    sp.planners = {"hire[tour_order=0]", "hire[tour_order=0]"};
    BOOST_CHECK_THROW(enumerateEpisodes(sp), hire::InvalidInput);
    sp.planners = {"hire", "hyre[tour_order=0]"};
    BOOST_CHECK_THROW(enumerateEpisodes(sp), hire::InvalidInput);
}

BOOST_AUTO_TEST_CASE(overrides_are_checked_by_the_planner)
{
    EpisodeConfig c;
    c.planner = "hire";
    c.plannerParams = PlannerVariant::parse("hire[tour_order=0,alpha=0.6]").params;
    bool tourOrder = true;
    for (const PlannerParam &p : plannerParams(c))
        if (p.name == "tour_order")
            tourOrder = p.value != "0" && p.value != "false";
    BOOST_TEST(!tourOrder);
    c.plannerParams = PlannerVariant::parse("hire[no_such_parameter=1]").params;
    BOOST_CHECK_THROW(plannerParams(c), hire::InvalidInput);
    c.plannerParams = PlannerVariant::parse("hire[alpha=7]").params;  // alpha is in [0, 1]
    BOOST_CHECK_THROW(plannerParams(c), hire::InvalidInput);
}
