#ifndef HIRE_PLANNERS_HIRE_ROADMAP_H
#define HIRE_PLANNERS_HIRE_ROADMAP_H

#include <ompl/datastructures/NearestNeighbors.h>
#include <boost/graph/adjacency_list.hpp>
#include <limits>
#include <memory>
#include <unordered_set>
#include <vector>

#include "hire/core/Types.h"

namespace hire::planners
{
    /// One roadmap node (paper IV-B/IV-C): a position plus its yaw-binned information gain.
    struct RoadmapNode
    {
        Vec3 position{Vec3::Zero()};
        std::vector<double> gains;  ///< IG per yaw bin (empty until evaluated)
        double bestGain{0.0};       ///< max over bins (the priority of the node in PQ_ig)
        double bestYaw{0.0};        ///< yaw of bestGain
        std::size_t gainEpoch{0};   ///< map epoch at which gains were evaluated (0 = never)
        bool alive{true};           ///< false once pruned
    };

    /**
     * The persistent probabilistic roadmap of HIRE: nodes with positions and information gain, an
     * undirected Boost.Graph of collision-free edges weighted by length, and a nearest-neighbour
     * structure over positions (OMPL's GNAT, the structure OMPL's PRM uses; the paper uses a
     * k-d tree). Pruned nodes keep their index (so indices stay valid) but lose their edges and
     * leave the nearest-neighbour structure. Queries are const but not thread-safe (the planner is
     * single-threaded, as OMPL's PRM is outside its growth threads).
     */
    class Roadmap
    {
    public:
        using Graph =
            boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                  boost::property<boost::edge_weight_t, double>>;
        static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

        Roadmap();

        void clear();
        std::size_t addNode(const Vec3 &p);
        void addEdge(std::size_t a, std::size_t b);
        void removeEdge(std::size_t a, std::size_t b);
        /// Prunes a node: removes its edges and takes it out of nearest-neighbour queries.
        void removeNode(std::size_t i);
        bool hasEdge(std::size_t a, std::size_t b) const;

        std::size_t nodeCount() const { return nodes_.size(); }  ///< including pruned ones
        std::size_t aliveCount() const { return alive_; }
        std::size_t edgeCount() const { return boost::num_edges(graph_); }
        RoadmapNode &node(std::size_t i) { return nodes_[i]; }
        const RoadmapNode &node(std::size_t i) const { return nodes_[i]; }
        const Graph &graph() const { return graph_; }
        std::vector<std::size_t> neighbours(std::size_t i) const;

        /// Nearest alive node to p (kNone if the roadmap is empty).
        std::size_t nearest(const Vec3 &p) const;
        /// Up to k nearest alive nodes, nearest first.
        std::vector<std::size_t> kNearest(const Vec3 &p, std::size_t k) const;
        /// Alive nodes within radius r of p.
        std::vector<std::size_t> withinRadius(const Vec3 &p, double r) const;

        /// Dijkstra from source over edge lengths: distance (inf if unreachable) and predecessor.
        /// Nodes in `avoid` (if given) are not passed through.
        void shortestPaths(std::size_t source, std::vector<double> &distance,
                           std::vector<std::size_t> &predecessor,
                           const std::unordered_set<std::size_t> *avoid = nullptr) const;
        /// Node sequence source..target from a predecessor vector (empty if unreachable).
        static std::vector<std::size_t> extractPath(std::size_t source, std::size_t target,
                                                    const std::vector<std::size_t> &predecessor);

    private:
        const Vec3 &positionOf(std::size_t i) const
        {
            return i == kNone ? query_ : nodes_[i].position;
        }

        std::vector<RoadmapNode> nodes_;
        mutable Vec3 query_{
            Vec3::Zero()};  ///< point of the running query (queries are not concurrent)
        Graph graph_;
        std::shared_ptr<ompl::NearestNeighbors<std::size_t>> nn_;
        std::size_t alive_{0};
    };
}  // namespace hire::planners

#endif
