#define BOOST_TEST_MODULE WorldMesh
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hire/sim/GroundTruth.h"
#include "hire/sim/MeshLoader.h"
#include "hire/sim/StaticScene.h"
#include "hire/sim/WorldLoader.h"
#include "sim/SimTestUtil.h"

namespace fs = std::filesystem;
using hire::Box3;
using hire::Vec3;
using hire::sim::World;
using hire::test::errorOf;

namespace
{
    const fs::path kDir = fs::temp_directory_path() / "hire_test_world_mesh";

    void writeFile(const fs::path &p, const std::string &text)
    {
        fs::create_directories(p.parent_path());
        std::ofstream(p) << text;
    }

    /// OBJ cube [-h, h]^3 (six quads; Assimp triangulates them into 12 triangles).
    std::string cubeObj(double h)
    {
        std::string s;
        for (int k = 0; k < 8; ++k)
            s += "v " + std::to_string(k & 1 ? h : -h) + " " + std::to_string(k & 2 ? h : -h) +
                 " " + std::to_string(k & 4 ? h : -h) + "\n";
        s += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
        return s;
    }

    /// A world of one static model holding a mesh collision; model pose yaw 90 deg at
    /// (10, 0, 0), link pose (1, 0, 0), collision pose (0, 0, 1).
    std::string meshWorld(const std::string &uri, const std::string &scale = "2 4 1")
    {
        return "<?xml version='1.0'?><sdf version='1.7'><world name='m'>"
               "<model name='cube'><static>1</static><pose>10 0 0 0 0 1.5707963267948966</pose>"
               "<link name='l'><pose>1 0 0 0 0 0</pose><collision name='c'>"
               "<pose>0 0 1 0 0 0</pose><geometry><mesh><uri>" +
               uri + "</uri><scale>" + scale +
               "</scale></mesh></geometry></collision></link></model></world></sdf>";
    }

    Box3 meshBounds(const World &w)
    {
        Box3 b;
        for (const auto &m : w.meshes)
            for (const auto &t : m.triangles)
                b.extend(t.a).extend(t.b).extend(t.c);
        return b;
    }

    bool near(const Vec3 &a, const Vec3 &b)
    {
        return (a - b).norm() < 1e-9;
    }

    /// Sets (or with value null unsets) an environment variable for the scope.
    struct ScopedEnv
    {
        std::string name;
        std::string old;
        bool had;
        ScopedEnv(const std::string &n, const char *value) : name(n)
        {
            const char *o = std::getenv(n.c_str());
            had = o != nullptr;
            old = o ? o : "";
            if (value)
                setenv(n.c_str(), value, 1);
            else
                unsetenv(n.c_str());
        }
        ~ScopedEnv()
        {
            if (had)
                setenv(name.c_str(), old.c_str(), 1);
            else
                unsetenv(name.c_str());
        }
    };
}  // namespace

// The cube [-0.5, 0.5]^3 scaled by (2, 4, 1) is x in [-1, 1], y in [-2, 2], z in [-0.5, 0.5];
// the collision and link poses put its centre at (1, 0, 1) in the model frame, and the model's
// 90 deg yaw turns model x into world y and model y into world -x: world (10, 1, 1), extents
// x in [8, 12], y in [0, 2], z in [0.5, 1.5].
BOOST_AUTO_TEST_CASE(pose_and_scale_compose_like_boxes)
{
    ScopedEnv noGazebo("GAZEBO_MODEL_PATH", nullptr);
    writeFile(kDir / "pose" / "cube.obj", cubeObj(0.5));
    const fs::path world = kDir / "pose" / "cube.world";
    writeFile(world, meshWorld("cube.obj"));
    const World w = hire::sim::loadWorld(world.string());
    BOOST_REQUIRE(w.meshes.size() == 1u);
    BOOST_TEST(w.meshes[0].name == "cube/l/c");
    BOOST_TEST(w.triangleCount() == 12u);
    const Box3 b = meshBounds(w);
    BOOST_TEST(near(b.min(), Vec3(8, 0, 0.5)), b.min().transpose());
    BOOST_TEST(near(b.max(), Vec3(12, 2, 1.5)), b.max().transpose());
    // bounds: the mesh in x, y and [0, top] in z
    BOOST_TEST(near(w.bounds.min(), Vec3(8, 0, 0)));
    BOOST_TEST(near(w.bounds.max(), Vec3(12, 2, 1.5)));

    // file:// is the same file
    writeFile(world, meshWorld("file://" + (kDir / "pose" / "cube.obj").string()));
    BOOST_TEST(near(meshBounds(hire::sim::loadWorld(world.string())).max(), Vec3(12, 2, 1.5)));
}

BOOST_AUTO_TEST_CASE(queries_treat_the_mesh_as_a_surface)
{
    writeFile(kDir / "q" / "cube.obj", cubeObj(0.5));
    const fs::path world = kDir / "q" / "cube.world";
    writeFile(world, meshWorld("cube.obj"));
    World w = hire::sim::loadWorld(world.string());
    const double inf = std::numeric_limits<double>::infinity();
    // rays: to the face x = 8 from x = 0; down onto the top z = 1.5 from z = 5; from inside
    // the closed surface to the far face x = 12 (a surface, not a solid: no hit at 0)
    BOOST_TEST(std::abs(w.raycast(Vec3(0, 1, 1), Vec3(1, 0, 0), inf, 0, false) - 8.0) < 1e-9);
    BOOST_TEST(std::abs(w.raycast(Vec3(10, 1, 5), Vec3(0, 0, -1), inf, 0, false) - 3.5) < 1e-9);
    BOOST_TEST(std::abs(w.raycast(Vec3(10, 1, 1), Vec3(1, 0, 0), inf, 0, false) - 2.0) < 1e-9);
    BOOST_TEST(std::isinf(w.raycast(Vec3(0, 1, 1), Vec3(1, 0, 0), 7.9, 0, false)));
    // a ray past the cube (y = 2.5) hits nothing but the floor, which it never reaches
    BOOST_TEST(std::isinf(w.raycast(Vec3(0, 2.5, 1), Vec3(1, 0, 0), inf, 0, false)));
    // points: on a face, inside, outside
    BOOST_TEST(w.isOccupied(Vec3(8, 1, 1), 0));
    BOOST_TEST(w.isOccupied(Vec3(10, 2, 1.2), 0));
    BOOST_TEST(!w.isOccupied(Vec3(10, 1, 1), 0));
    BOOST_TEST(!w.isOccupied(Vec3(7.9, 1, 1), 0));
    // boxes (half 0.25): crossing the face x = 8, clear of it, touching it, inside the cube
    const Vec3 h(0.25, 0.25, 0.25);
    BOOST_TEST(w.collidesStatic(Vec3(7.9, 1, 1), h, 0));
    BOOST_TEST(!w.collidesStatic(Vec3(7.7, 1, 1), h, 0));
    BOOST_TEST(!w.collidesStatic(Vec3(7.75, 1, 1), h, 0));
    BOOST_TEST(!w.collidesStatic(Vec3(10, 1, 1), h, 0));
    BOOST_TEST(w.collidesStatic(Vec3(10, 1, 1.4), h, 0));  // reaches through the top
    // distances (z = 1.3 keeps the floor 1.05 away): 8 - 7.25 to the face; 0 when crossing;
    // from inside, to the top 1.5 - 1.25
    BOOST_TEST(std::abs(w.distanceStatic(Vec3(7, 1, 1.3), h, 0, inf) - 0.75) < 1e-9);
    BOOST_TEST(w.distanceStatic(Vec3(7.9, 1, 1), h, 0, inf) == 0.0);
    BOOST_TEST(std::abs(w.distanceStatic(Vec3(10, 1, 1), h, 0, inf) - 0.25) < 1e-9);
    // diagonal: from the box edge x = 7.25, y = -0.25 to the cube edge x = 8, y = 0
    BOOST_TEST(std::abs(w.distanceStatic(Vec3(7, -0.5, 1.3), h, 0, inf) - std::hypot(0.75, 0.25)) <
               1e-9);
    BOOST_TEST(std::isinf(w.distanceStatic(Vec3(7, 1, 1.3), h, 0, 0.5)));
}

// A wall between voxel centres: the plane x = 2.02 (y in [0, 4], z in [0, 3]) passes no voxel
// centre of the 0.1 m grid, yet it occupies the voxels it meets (x in [2.0, 2.1]) and the
// reachable space is the 20 voxel columns before it: 20 x 40 x 30 voxels. A plane exactly on
// the voxel face x = 2.0 touches both neighbours: 2 x 40 x 30 occupied, 19 x 40 x 30 reachable.
BOOST_AUTO_TEST_CASE(ground_truth_voxelises_the_surface)
{
    for (const double x : {2.02, 2.0})
    {
        World w;
        w.name = "wall";
        w.floor = false;
        w.bounds = Box3(Vec3(0, 0, 0), Vec3(4, 4, 3));
        w.start = Vec3(1, 2, 1);
        hire::sim::TriangleMesh m;
        m.name = "wall";
        m.triangles = {{Vec3(x, 0, 0), Vec3(x, 4, 0), Vec3(x, 4, 3)},
                       {Vec3(x, 0, 0), Vec3(x, 4, 3), Vec3(x, 0, 3)}};
        w.meshes.push_back(m);
        const hire::sim::GroundTruth truth(w);
        const bool between = x > 2.0;
        BOOST_TEST(truth.occupiedCount() == (between ? 1u : 2u) * 40u * 30u);
        BOOST_TEST(truth.reachableCount() == (between ? 20u : 19u) * 40u * 30u);
        BOOST_TEST(truth.isOccupied(Vec3(2.05, 2.05, 1.05)));
        BOOST_TEST(truth.isOccupied(Vec3(1.95, 2.05, 1.05)) == !between);
        BOOST_TEST(!truth.isReachable(Vec3(3, 2, 1)));
        BOOST_TEST(!truth.isOccupied(Vec3(2.15, 2.05, 1.05)));
    }
}

BOOST_AUTO_TEST_CASE(model_uris_follow_the_search_order)
{
    // the same model name in three folders, each with a cube of its own size
    const fs::path root = kDir / "search";
    writeFile(root / "models" / "thing" / "meshes" / "m.obj", cubeObj(0.5));  // ../models
    writeFile(root / "gazebo" / "thing" / "meshes" / "m.obj", cubeObj(1.0));  // env
    writeFile(root / "extra" / "thing" / "meshes" / "m.obj", cubeObj(1.5));   // --model-path
    const fs::path world = root / "worlds" / "w.world";
    writeFile(world, meshWorld("model://thing/meshes/m.obj", "1 1 1"));
    const auto halfX = [](const World &w) { return 0.5 * meshBounds(w).sizes().x(); };
    {
        ScopedEnv env("GAZEBO_MODEL_PATH", nullptr);
        BOOST_TEST(std::abs(halfX(hire::sim::loadWorld(world.string())) - 0.5) < 1e-9);
    }
    const std::string gazebo = "/nonexistent/a:" + (root / "gazebo").string();
    ScopedEnv env("GAZEBO_MODEL_PATH", gazebo.c_str());
    ScopedEnv sdf("SDF_PATH", "/nonexistent/sdf");
    ScopedEnv home("HOME", "/nonexistent/home");
    BOOST_TEST(std::abs(halfX(hire::sim::loadWorld(world.string())) - 1.0) < 1e-9);
    hire::sim::WorldOptions opt;
    opt.modelPaths = {(root / "nowhere").string(), (root / "extra").string()};
    BOOST_TEST(std::abs(halfX(hire::sim::loadWorld(world.string(), opt)) - 1.5) < 1e-9);

    const std::vector<std::string> path =
        hire::sim::modelSearchPath(opt.modelPaths, world.string());
    const std::vector<std::string> want{
        (root / "nowhere").string(),       (root / "extra").string(), "/nonexistent/a",
        (root / "gazebo").string(),        "/nonexistent/sdf",        (root / "models").string(),
        "/nonexistent/home/.gazebo/models"};
    BOOST_TEST(path == want, boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(missing_and_unreadable_meshes_are_refused)
{
    ScopedEnv env("GAZEBO_MODEL_PATH", "/nonexistent/gz");
    const fs::path root = kDir / "bad";
    const fs::path world = root / "worlds" / "w.world";
    writeFile(world, meshWorld("model://nothing/meshes/x.dae"));
    hire::sim::WorldOptions opt;
    opt.modelPaths = {"/nonexistent/extra"};
    std::string e = errorOf([&] { hire::sim::loadWorld(world.string(), opt); });
    BOOST_TEST(e.find("w.world") != std::string::npos, e);
    BOOST_TEST(e.find("model://nothing/meshes/x.dae") != std::string::npos, e);
    BOOST_TEST(e.find("/nonexistent/extra") != std::string::npos, e);
    BOOST_TEST(e.find("/nonexistent/gz") != std::string::npos, e);
    BOOST_TEST(e.find((root / "models").string()) != std::string::npos, e);

    writeFile(root / "worlds" / "bad.stl", "this is not a mesh\n");
    writeFile(world, meshWorld("bad.stl"));
    e = errorOf([&] { hire::sim::loadWorld(world.string()); });
    BOOST_TEST(e.find((root / "worlds" / "bad.stl").string()) != std::string::npos, e);
    BOOST_TEST(e.find("cannot be read") != std::string::npos, e);

    writeFile(world, meshWorld("cube.obj", "1 0 1"));
    writeFile(root / "worlds" / "cube.obj", cubeObj(0.5));
    e = errorOf([&] { hire::sim::loadWorld(world.string()); });
    BOOST_TEST(e.find("<scale>") != std::string::npos, e);
}

BOOST_AUTO_TEST_CASE(an_ascii_stl_loads)
{
    const fs::path root = kDir / "stl";
    writeFile(root / "tri.stl",
              "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
              "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
    const auto tris = hire::sim::readMeshFile((root / "tri.stl").string());
    BOOST_REQUIRE(tris.size() == 1u);
    const Box3 b = Box3(tris[0].a, tris[0].a).extend(tris[0].b).extend(tris[0].c);
    BOOST_TEST(near(b.min(), Vec3(0, 0, 0)));
    BOOST_TEST(near(b.max(), Vec3(1, 1, 0)));
}

// Assimp 5.2 dereferences null on a COLLADA <float_array> without its count attribute (found by
// the mesh_file fuzz target): the import runs in a child process, so the file is refused by
// name and this process goes on. The same file with count loads its one triangle.
BOOST_AUTO_TEST_CASE(a_file_the_importer_crashes_on_is_refused)
{
    const auto dae = [](const std::string &countAttribute)
    {
        return "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
               "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" "
               "version=\"1.4.1\">\n"
               "<library_geometries><geometry id=\"g\"><mesh>\n"
               "<source id=\"p\"><float_array id=\"pa\" " +
               countAttribute +
               ">0 0 0 1 0 0 0 1 0</float_array>\n"
               "<technique_common><accessor source=\"#pa\" count=\"3\" stride=\"3\">\n"
               "<param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
               "<param name=\"Z\" type=\"float\"/>\n"
               "</accessor></technique_common></source>\n"
               "<vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/></vertices>\n"
               "<triangles count=\"1\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/>"
               "<p>0 1 2</p></triangles>\n"
               "</mesh></geometry></library_geometries>\n"
               "<library_visual_scenes><visual_scene id=\"s\"><node id=\"n\">"
               "<instance_geometry url=\"#g\"/></node></visual_scene></library_visual_scenes>\n"
               "<scene><instance_visual_scene url=\"#s\"/></scene>\n</COLLADA>\n";
    };
    const fs::path root = kDir / "crash";
    writeFile(root / "good.dae", dae("count=\"9\""));
    BOOST_TEST(hire::sim::readMeshFile((root / "good.dae").string()).size() == 1u);

    writeFile(root / "nocount.dae", dae(""));
    const std::string e =
        errorOf([&] { hire::sim::readMeshFile((root / "nocount.dae").string()); });
    BOOST_TEST(e.find((root / "nocount.dae").string()) != std::string::npos, e);
    BOOST_TEST(e.find("crashed") != std::string::npos, e);
}

// The paper authors' tunnel (COLLADA, Z_UP, metres; its node matrix scales millimetres): the
// floor lies at z = 0 and the tube runs 50 m along x, 8 m wide and 8 m tall.
BOOST_AUTO_TEST_CASE(shared_tunnel_loads)
{
    const fs::path world = fs::path(HIRE_SHARED_WORLDS) / "sdf" / "tunnel_straight_static.world";
    if (!fs::exists(world))
    {
        BOOST_TEST_MESSAGE("skipped: " << world << " not found (HIRE_SHARED_WORLDS)");
        return;
    }
    ScopedEnv env("GAZEBO_MODEL_PATH", nullptr);
    const World w = hire::sim::loadWorld(world.string());
    BOOST_REQUIRE(w.meshes.size() == 1u);
    BOOST_TEST(w.triangleCount() > 0u);
    const Box3 b = meshBounds(w);
    BOOST_TEST_MESSAGE("tunnel mesh bounds " << b.min().transpose() << " .. "
                                             << b.max().transpose());
    BOOST_TEST(std::abs(b.min().z()) < 0.05, b.min().transpose());
    BOOST_TEST(std::abs(b.sizes().x() - 50.0) < 0.5, b.sizes().transpose());
    BOOST_TEST(std::abs(b.sizes().y() - 8.0) < 0.5, b.sizes().transpose());
    BOOST_TEST(std::abs(b.sizes().z() - 8.0) < 0.5, b.sizes().transpose());
}

namespace
{
    /// Runs a tool of the build with the arguments; returns its exit code, stdout and stderr.
    int runTool(const std::string &tool, const std::string &args, std::string &out,
                std::string &err)
    {
        const fs::path errFile = kDir / "stderr.txt";
        const int code =
            hire::test::runCommand((fs::path(HIRE_BINARY_DIR) / "demos" / tool).string() + " " +
                                       args + " 2>" + errFile.string(),
                                   out);
        std::ifstream in(errFile);
        err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        return code;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(hire_world_takes_model_paths_and_counts_triangles)
{
    if (!fs::exists(fs::path(HIRE_BINARY_DIR) / "demos" / "hire_world"))
    {
        BOOST_TEST_MESSAGE("skipped: hire_world not built");
        return;
    }
    ScopedEnv env("GAZEBO_MODEL_PATH", nullptr);
    const fs::path root = kDir / "cli";
    writeFile(root / "lib" / "box" / "m.obj", cubeObj(0.5));
    const fs::path world = root / "worlds" / "w.world";
    writeFile(world, meshWorld("model://box/m.obj"));
    std::string out, err;
    BOOST_TEST(runTool("hire_world", world.string(), out, err) == 2);
    BOOST_TEST(err.find("model://box/m.obj") != std::string::npos, err);
    BOOST_TEST(err.find((root / "models").string()) != std::string::npos, err);
    BOOST_REQUIRE(
        runTool("hire_world",
                world.string() + " --model-path " + (root / "lib").string() + " --start 9,-1,1",
                out, err) == 0);
    const auto j = nlohmann::json::parse(out);
    BOOST_TEST(j["counts"]["meshes"].get<int>() == 1);
    BOOST_TEST(j["counts"]["mesh_triangles"].get<int>() == 12);
}

// Gazebo's building editor writes boxes of zero extent (a wall segment of zero length). A box
// 4 x 0 x 3 m standing at x = 2.02 (yawed 90 deg, so its zero axis is x) is the rectangle
// y in [0, 4], z in [0, 3]: two triangles, voxelised like the mesh wall above (1 x 40 x 30
// voxels, the 20 columns before it reachable) and hit by rays; a box 2 x 0 x 0 m is a line and
// is skipped. Each is named in the world's notes.
BOOST_AUTO_TEST_CASE(boxes_of_zero_extent_are_surfaces_or_skipped)
{
    const fs::path world = kDir / "flat" / "flat.world";
    writeFile(world,
              "<?xml version='1.0'?><sdf version='1.7'><world name='f'>"
              "<model name='b'><static>1</static><pose>2.02 2 1.5 0 0 1.5707963267948966</pose>"
              "<link name='l'><collision name='wall'><geometry><box><size>4 0 3</size></box>"
              "</geometry></collision><collision name='line'><pose>-1 0 0 0 0 0</pose>"
              "<geometry><box><size>2 0 0</size></box></geometry></collision></link></model>"
              "<model name='posts'><static>1</static><link name='l'>"
              "<collision name='a'><pose>-0.5 -0.5 1.5 0 0 0</pose><geometry><box>"
              "<size>0.1 0.1 3</size></box></geometry></collision>"
              "<collision name='b'><pose>4.5 4.5 1.5 0 0 0</pose><geometry><box>"
              "<size>0.1 0.1 3</size></box></geometry></collision></link></model>"
              "</world></sdf>");
    hire::sim::WorldOptions opt;
    opt.start = Vec3(1, 2, 1);
    World w = hire::sim::loadWorld(world.string(), opt);
    BOOST_REQUIRE_EQUAL(w.meshes.size(), 1u);
    BOOST_TEST(w.triangleCount() == 2u);
    BOOST_TEST(w.boxes.size() == 2u);  // the posts that make the world's bounds
    BOOST_REQUIRE_EQUAL(w.notes.size(), 2u);
    BOOST_TEST(w.notes[0].find("b/l/wall") != std::string::npos);
    BOOST_TEST(w.notes[0].find("kept as a surface") != std::string::npos);
    BOOST_TEST(w.notes[1].find("b/l/line") != std::string::npos);
    BOOST_TEST(w.notes[1].find("skipped") != std::string::npos);
    BOOST_TEST(near(meshBounds(w).min(), Vec3(2.02, 0, 0)));
    BOOST_TEST(near(meshBounds(w).max(), Vec3(2.02, 4, 3)));
    const double inf = std::numeric_limits<double>::infinity();
    BOOST_TEST(std::abs(w.raycast(Vec3(0, 2, 1), Vec3(1, 0, 0), inf, 0, false) - 2.02) < 1e-9);
    w.floor = false;
    w.bounds = Box3(Vec3(0, 0, 0), Vec3(4, 4, 3));  // the posts lie outside
    const hire::sim::GroundTruth truth(w);
    BOOST_TEST(truth.occupiedCount() == 40u * 30u);
    BOOST_TEST(truth.reachableCount() == 20u * 40u * 30u);
}
