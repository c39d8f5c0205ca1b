#include "hire/planners/hire/Roadmap.h"

// NearestNeighborsGNATNoThreadSafety.h uses std::cout without including <iostream>.
#include <iostream>

#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <functional>

namespace hire::planners
{
    Roadmap::Roadmap()
        : nn_(std::make_shared<ompl::NearestNeighborsGNATNoThreadSafety<std::size_t>>())
    {
        // Queries pass kNone, which stands for the query point query_.
        nn_->setDistanceFunction([this](const std::size_t &a, const std::size_t &b)
                                 { return (positionOf(a) - positionOf(b)).norm(); });
    }

    void Roadmap::clear()
    {
        nn_->clear();
        graph_.clear();
        nodes_.clear();
        alive_ = 0;
    }

    std::size_t Roadmap::addNode(const Vec3 &p)
    {
        const std::size_t i = nodes_.size();
        RoadmapNode n;
        n.position = p;
        nodes_.push_back(n);
        boost::add_vertex(graph_);
        nn_->add(i);
        ++alive_;
        return i;
    }

    void Roadmap::addEdge(std::size_t a, std::size_t b)
    {
        if (a == b || hasEdge(a, b))
            return;
        boost::add_edge(a, b, (nodes_[a].position - nodes_[b].position).norm(), graph_);
    }

    void Roadmap::removeEdge(std::size_t a, std::size_t b)
    {
        boost::remove_edge(a, b, graph_);
    }

    void Roadmap::removeNode(std::size_t i)
    {
        if (!nodes_[i].alive)
            return;
        boost::clear_vertex(i, graph_);
        nn_->remove(i);
        nodes_[i].alive = false;
        --alive_;
    }

    bool Roadmap::hasEdge(std::size_t a, std::size_t b) const
    {
        return boost::edge(a, b, graph_).second;
    }

    std::vector<std::size_t> Roadmap::neighbours(std::size_t i) const
    {
        std::vector<std::size_t> out;
        for (auto [it, end] = boost::adjacent_vertices(i, graph_); it != end; ++it)
            out.push_back(*it);
        return out;
    }

    std::size_t Roadmap::nearest(const Vec3 &p) const
    {
        if (alive_ == 0)
            return kNone;
        query_ = p;
        return nn_->nearest(kNone);
    }

    std::vector<std::size_t> Roadmap::kNearest(const Vec3 &p, std::size_t k) const
    {
        std::vector<std::size_t> out;
        if (alive_ == 0)
            return out;
        query_ = p;
        nn_->nearestK(kNone, k, out);
        return out;
    }

    std::vector<std::size_t> Roadmap::withinRadius(const Vec3 &p, double r) const
    {
        std::vector<std::size_t> out;
        if (alive_ == 0)
            return out;
        query_ = p;
        nn_->nearestR(kNone, r, out);
        return out;
    }

    void Roadmap::shortestPaths(std::size_t source, std::vector<double> &distance,
                                std::vector<std::size_t> &predecessor,
                                const std::unordered_set<std::size_t> *avoid) const
    {
        const std::size_t n = boost::num_vertices(graph_);
        distance.assign(n, kInfinity);
        predecessor.resize(n);
        const auto index = boost::get(boost::vertex_index, graph_);
        auto run = [&](const auto &graph)
        {
            boost::dijkstra_shortest_paths(
                graph, source,
                boost::predecessor_map(
                    boost::make_iterator_property_map(predecessor.begin(), index))
                    .distance_map(boost::make_iterator_property_map(distance.begin(), index))
                    .weight_map(boost::get(boost::edge_weight, graph_))
                    .vertex_index_map(index)
                    .distance_inf(kInfinity));
        };
        // The filtered view costs a std::function call per edge: only when there is something
        // to avoid (the tour order runs one search per goal region).
        if (avoid == nullptr || avoid->empty())
            return run(graph_);
        auto keep = [avoid, source](std::size_t v) { return v == source || !avoid->count(v); };
        run(boost::filtered_graph<Graph, boost::keep_all, std::function<bool(std::size_t)>>(
            graph_, boost::keep_all(), keep));
    }

    std::vector<std::size_t> Roadmap::extractPath(std::size_t source, std::size_t target,
                                                  const std::vector<std::size_t> &predecessor)
    {
        std::vector<std::size_t> path;
        for (std::size_t v = target;; v = predecessor[v])
        {
            path.push_back(v);
            if (v == source)
                break;
            if (predecessor[v] == v)
                return {};  // target not reachable from source
        }
        return {path.rbegin(), path.rend()};
    }
}  // namespace hire::planners
