#include "pathlab/core/CollisionChecker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <mutex>
#include <map>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBB.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "collision/FclObjects.h"
#include "pathlab/core/Error.h"

namespace pathlab::core
{

using detail::makeFclGeometry;
using detail::PlacedObject;

namespace
{

// Tags stored in FCL user data so callbacks can tell robot primitives from obstacles.
struct ObjectTag
{
    bool robot = false;
    int index = -1;  // element index (robot) or obstacle index
};

}  // namespace

struct CollisionChecker::Element
{
    int link = -1;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    ObjectTag tag;
};

struct CollisionChecker::Fcl
{
    std::vector<ObjectTag> tags;
    std::vector<std::unique_ptr<PlacedObject>> objects;
    fcl::DynamicAABBTreeCollisionManagerd manager;
};

// Per-thread scratch: robot FCL objects placed at the queried configuration.
struct CollisionChecker::Context
{
    std::vector<Eigen::Isometry3d> linkPoses;
    std::vector<std::unique_ptr<PlacedObject>> objects;
    // An inflated checker's certify(): the primitives at their base size, placed only when needed.
    std::vector<std::unique_ptr<PlacedObject>> baseObjects;
    bool basePlaced = false;
};

// Returns the context to the pool when the query ends.
struct CollisionChecker::ContextLease
{
    const CollisionChecker *owner = nullptr;
    std::unique_ptr<Context> context;
    ContextLease(const CollisionChecker *o, std::unique_ptr<Context> c) : owner(o), context(std::move(c)) {}
    ContextLease(ContextLease &&) = default;
    ~ContextLease()
    {
        if (context)
        {
            std::lock_guard<std::mutex> lock(owner->poolMutex_);
            owner->pool_.push_back(std::move(context));
        }
    }
    Context &operator*() const
    {
        return *context;
    }
};

std::string CollisionReport::describe() const
{
    if (!collision || pairs.empty())
        return {};
    const CollisionPair &p = pairs.front();
    std::string text = "link '" + p.link + "' hits " + (p.self ? "link '" : "obstacle '") + p.other + "'";
    if (pairs.size() > 1)
        text += " (and " + std::to_string(pairs.size() - 1) + " more)";
    return text;
}

CollisionChecker::CollisionChecker(std::shared_ptr<const RobotModel> robot, std::vector<Obstacle> obstacles,
                                   CollisionSettings settings)
  : robot_(std::move(robot))
  , obstacles_(std::move(obstacles))
  , settings_(std::move(settings))
  , fcl_(std::make_unique<Fcl>())
{
    if (!robot_)
        throw Error("CollisionChecker: no robot model");
    if (!(settings_.padding >= 0.0) || !std::isfinite(settings_.padding))
        throw Error("collision padding must be a finite length >= 0, got " + std::to_string(settings_.padding));
    buildGeometry();
    if (settings_.selfCollision)
        computeSelfCollisionPairs();
}

CollisionChecker::CollisionChecker(const CollisionChecker &base, const std::vector<double> &extraPadding)
  : robot_(base.robot_), obstacles_(base.obstacles_), settings_(base.settings_), fcl_(std::make_unique<Fcl>())
{
    buildGeometry(&extraPadding);
    // The base checker's pairs, not a new matrix: sampling with the padding would call more pairs "always in
    // contact" and drop them, and an inflated checker that skips a pair vouches for nothing about it.
    selfPairs_ = base.selfPairs_;
    disabledPairs_ = base.disabledPairs_;
    baseElements_ = base.elements_;  // same robot, same order: element i is the same primitive in both
}

std::shared_ptr<const CollisionChecker> CollisionChecker::grownForMotion(double radius) const
{
    if (!(radius >= 0.0) || !std::isfinite(radius))
        throw Error("motion radius must be a finite number >= 0, got " + std::to_string(radius));
    std::vector<double> extra = elementMotionBounds();
    for (double &e : extra)
        e *= radius;
    return std::shared_ptr<const CollisionChecker>(new CollisionChecker(*this, extra));
}

void CollisionChecker::buildGeometry(const std::vector<double> *extraPadding)
{
    const auto &links = robot_->links();
    linkElements_.resize(links.size());
    for (std::size_t l = 0; l < links.size(); ++l)
        for (const LinkGeometry &g : links[l].collision)
        {
            Element e;
            e.link = static_cast<int>(l);
            e.origin = g.origin;
            e.geometry =
                makeFclGeometry(g.shape, settings_.padding, extraPadding ? (*extraPadding)[elements_.size()] : 0.0);
            e.tag = {true, static_cast<int>(elements_.size())};
            linkElements_[l].push_back(static_cast<int>(elements_.size()));
            elements_.push_back(std::move(e));
        }

    // Obstacles never move: one broadphase manager, built once in one batch, only read afterwards. Registered one
    // by one, coincident obstacles cost O(N^2) in the dynamic AABB tree (40,000 took 48 s); the batch builds the
    // tree top-down in O(N log N).
    fcl_->tags.resize(obstacles_.size());
    std::vector<fcl::CollisionObjectd *> batch;
    batch.reserve(obstacles_.size());
    for (std::size_t i = 0; i < obstacles_.size(); ++i)
    {
        fcl_->tags[i] = {false, static_cast<int>(i)};
        auto object = std::make_unique<PlacedObject>(makeFclGeometry(obstacles_[i].shape, 0.0));
        object->place(obstacles_[i].pose);
        object->setUserData(&fcl_->tags[i]);
        batch.push_back(object.get());
        fcl_->objects.push_back(std::move(object));
    }
    fcl_->manager.registerObjects(batch);
    fcl_->manager.setup();
}

std::vector<double> CollisionChecker::elementMotionBounds() const
{
    // A point p of link K moves, per unit of joint j, by |axis_j x (p - o_j)| <= |p - o_j| (revolute) or by 1
    // (prismatic), whatever the configuration, so over a straight joint motion d it moves at most
    // sum_j r_j |d_j| <= |r| |d|, over the joints j above K, with r_j an upper bound on |p - o_j|. The bound on
    // |p - o_j| adds up, link by link from j down to K, the joint offsets (plus the travel of prismatic joints
    // between), then the element's offset in K and the radius of its (padded) primitive.
    const auto &links = robot_->links();
    const auto &joints = robot_->joints();
    std::vector<double> bounds;
    bounds.reserve(elements_.size());
    std::vector<double> direct(joints.size(), 0.0);    // per joint: the lever of the element's own chain
    std::vector<double> mimicked(joints.size(), 0.0);  // per master joint: the levers of mimic joints
    for (const Element &e : elements_)
    {
        const fcl::AABBd &box = e.geometry->aabb_local;
        // The farthest point of the geometry from the element's frame: a corner of its local box (a mesh's box
        // need not be centred on its frame; a primitive's is, and then this is half the diagonal).
        double corner = 0.0;
        for (int c = 0; c < 8; ++c)
            corner = std::max(corner,
                              Eigen::Vector3d(c & 1 ? box.max_.x() : box.min_.x(), c & 2 ? box.max_.y() : box.min_.y(),
                                              c & 4 ? box.max_.z() : box.min_.z())
                                  .norm());
        const bool centred = box.center().norm() == 0.0;
        double reach = e.origin.translation().norm() + (centred ? 0.5 * (box.max_ - box.min_).norm() : corner);
        double sum = 0.0;
        std::fill(direct.begin(), direct.end(), 0.0);
        std::fill(mimicked.begin(), mimicked.end(), 0.0);
        bool anyMimic = false;
        for (int l = e.link; l >= 0; l = links[static_cast<std::size_t>(l)].parent)
        {
            const Link &link = links[static_cast<std::size_t>(l)];
            const int driver = link.joint >= 0 ? link.joint : link.mimicOf;
            if (driver >= 0)
            {
                const auto j = static_cast<std::size_t>(driver);
                const double scale = link.joint >= 0 ? 1.0 : std::abs(link.mimicMultiplier);
                const double lever = (link.prismatic ? 1.0 : reach) * scale;
                if (link.joint >= 0)
                {
                    sum += lever * lever;
                    direct[j] += lever;
                }
                else
                {
                    mimicked[j] += lever;
                    anyMimic = true;
                }
                if (link.prismatic)
                    reach += scale * std::max(std::abs(joints[j].lower), std::abs(joints[j].upper)) +
                             (link.joint >= 0 ? 0.0 : std::abs(link.mimicOffset));
            }
            reach += link.jointOrigin.translation().norm();
        }
        // A mimic joint moves with its master: their levers add before squaring, (a + b)^2 = a^2 + 2ab + b^2.
        if (anyMimic)
            for (std::size_t j = 0; j < joints.size(); ++j)
                sum += mimicked[j] * mimicked[j] + 2.0 * direct[j] * mimicked[j];
        bounds.push_back(std::sqrt(sum));
    }
    return bounds;
}

double CollisionChecker::motionBound() const
{
    double largest = 0.0;
    for (double b : elementMotionBounds())
        largest = std::max(largest, b);
    return largest;
}

CollisionChecker::~CollisionChecker() = default;

CollisionChecker::ContextLease CollisionChecker::lease() const
{
    {
        std::lock_guard<std::mutex> lock(poolMutex_);
        if (!pool_.empty())
        {
            std::unique_ptr<Context> context = std::move(pool_.back());
            pool_.pop_back();
            return {this, std::move(context)};
        }
    }
    auto context = std::make_unique<Context>();
    context->linkPoses.resize(robot_->links().size());
    for (const Element &e : elements_)
    {
        auto object = std::make_unique<PlacedObject>(e.geometry);
        object->setUserData(const_cast<ObjectTag *>(&e.tag));
        context->objects.push_back(std::move(object));
    }
    for (const Element &e : baseElements_)
        context->baseObjects.push_back(std::make_unique<PlacedObject>(e.geometry));
    return {this, std::move(context)};
}

void CollisionChecker::place(Context &context, const double *q) const
{
    robot_->linkPoses(q, context.linkPoses.data());
    for (std::size_t i = 0; i < elements_.size(); ++i)
    {
        const Element &e = elements_[i];
        context.objects[i]->place(context.linkPoses[e.link] * e.origin);
    }
    context.basePlaced = false;
}

namespace
{

struct CollideData
{
    const std::vector<Obstacle> *obstacles = nullptr;
    const RobotModel *robot = nullptr;
    const void *elements = nullptr;
    bool allContacts = false;
    CollisionReport *report = nullptr;
    bool hit = false;
    std::function<int(int)> elementLink;
};

/// FCL's OBB test before its narrow phase: the broad phase pairs objects by world AABBs, which are looser than
/// OBBs for rotated links and walls, and a disjoint OBB pair cannot touch. Box–cylinder and capsule–box pairs
/// go to GJK (libccd), which costs many times the OBB test. Spheres are tested directly: FCL's sphere tests
/// are as cheap as the OBB test and a sphere's OBB is looser than the sphere. Every object here is a
/// PlacedObject (robot elements, obstacles, capsuleFree()'s query).
bool mayTouch(const fcl::CollisionObjectd &a, const fcl::CollisionObjectd &b)
{
    if (a.getNodeType() == fcl::GEOM_SPHERE || b.getNodeType() == fcl::GEOM_SPHERE)
        return true;
    return static_cast<const PlacedObject &>(a).worldObb().overlap(static_cast<const PlacedObject &>(b).worldObb());
}

bool collideCallback(fcl::CollisionObjectd *a, fcl::CollisionObjectd *b, void *raw)
{
    auto *data = static_cast<CollideData *>(raw);
    if (data->hit && !data->allContacts)
        return true;
    if (!mayTouch(*a, *b))
        return false;
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    if (fcl::collide(a, b, request, result) == 0)
        return false;
    data->hit = true;
    if (data->report)
    {
        const auto *ta = static_cast<const ObjectTag *>(a->getUserData());
        const auto *tb = static_cast<const ObjectTag *>(b->getUserData());
        const ObjectTag *robotTag = ta->robot ? ta : tb;
        const ObjectTag *obstacleTag = ta->robot ? tb : ta;
        const std::string &link = data->robot->links()[data->elementLink(robotTag->index)].name;
        const std::string &obstacle = (*data->obstacles)[obstacleTag->index].name;
        bool seen = std::any_of(data->report->pairs.begin(), data->report->pairs.end(),
                                [&](const CollisionPair &p) { return p.link == link && p.other == obstacle; });
        if (!seen)
            data->report->pairs.push_back({link, obstacle, false});
        data->report->collision = true;
    }
    return !data->allContacts;
}

struct DistanceData
{
    double best = std::numeric_limits<double>::infinity();
    const ObjectTag *robotTag = nullptr;
    const ObjectTag *obstacleTag = nullptr;
    Eigen::Vector3d pointRobot = Eigen::Vector3d::Zero();
    Eigen::Vector3d pointObstacle = Eigen::Vector3d::Zero();
};

bool distanceCallback(fcl::CollisionObjectd *a, fcl::CollisionObjectd *b, void *raw, double &dist)
{
    auto *data = static_cast<DistanceData *>(raw);
    fcl::DistanceRequestd request;
    request.enable_nearest_points = true;
    fcl::DistanceResultd result;
    double d = fcl::distance(a, b, request, result);
    if (d < 0.0)
        d = 0.0;  // penetrating: libccd reports -1; clearance is 0
    if (d < data->best)
    {
        const auto *ta = static_cast<const ObjectTag *>(a->getUserData());
        data->best = d;
        data->robotTag = ta->robot ? ta : static_cast<const ObjectTag *>(b->getUserData());
        data->obstacleTag = ta->robot ? static_cast<const ObjectTag *>(b->getUserData()) : ta;
        data->pointRobot = ta->robot ? result.nearest_points[0] : result.nearest_points[1];
        data->pointObstacle = ta->robot ? result.nearest_points[1] : result.nearest_points[0];
    }
    dist = data->best;
    return data->best <= 0.0;
}

}  // namespace

namespace
{

/// Calls visit(link pair index, element a, element b) for the primitives of the checked link pairs whose AABBs
/// and OBBs overlap, until visit returns true. @return whether it did.
template <typename Visit>
bool forEachCloseSelfPair(const std::vector<std::pair<int, int>> &pairs,
                          const std::vector<std::vector<int>> &linkElements,
                          const std::vector<std::unique_ptr<PlacedObject>> &objects, Visit &&visit)
{
    for (std::size_t p = 0; p < pairs.size(); ++p)
        for (int ea : linkElements[static_cast<std::size_t>(pairs[p].first)])
            for (int eb : linkElements[static_cast<std::size_t>(pairs[p].second)])
            {
                const PlacedObject &oa = *objects[static_cast<std::size_t>(ea)];
                const PlacedObject &ob = *objects[static_cast<std::size_t>(eb)];
                if (oa.aabbOverlaps(ob) && mayTouch(oa, ob) && visit(p, ea, eb))
                    return true;
            }
    return false;
}

}  // namespace

bool CollisionChecker::selfCollide(Context &context, const CollisionQuery &query, CollisionReport *report) const
{
    bool hit = false;
    std::size_t lastHit = selfPairs_.size();  // a link pair is reported once, whichever primitives touch
    fcl::CollisionRequestd request;
    forEachCloseSelfPair(
        selfPairs_, linkElements_, context.objects,
        [&](std::size_t p, int ea, int eb)
        {
            if (p == lastHit)
                return false;
            fcl::CollisionResultd result;
            if (fcl::collide(context.objects[static_cast<std::size_t>(ea)].get(),
                             context.objects[static_cast<std::size_t>(eb)].get(), request, result) == 0)
                return false;
            hit = true;
            lastHit = p;
            if (report)
            {
                report->collision = true;
                report->pairs.push_back({robot_->links()[static_cast<std::size_t>(selfPairs_[p].first)].name,
                                         robot_->links()[static_cast<std::size_t>(selfPairs_[p].second)].name, true});
            }
            return !query.allContacts;
        });
    return hit;
}

namespace
{

bool touches(const fcl::CollisionObjectd &a, const fcl::CollisionObjectd &b)
{
    if (!mayTouch(a, b))
        return false;
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    return fcl::collide(&a, &b, request, result) > 0;
}

struct CertifyData
{
    std::function<const PlacedObject &(int)> baseObject;  // element index -> the primitive at base size
    bool uncertified = false;                             // a grown primitive touches something
    bool colliding = false;                               // and at base size it does too
};

bool certifyCallback(fcl::CollisionObjectd *a, fcl::CollisionObjectd *b, void *raw)
{
    auto *data = static_cast<CertifyData *>(raw);
    if (!mayTouch(*a, *b))
        return false;
    // The base primitive first: in a colliding state (most of a blocked curve's probes) one narrow phase
    // settles it; only a free one needs the grown primitive's.
    const auto *ta = static_cast<const ObjectTag *>(a->getUserData());
    const fcl::CollisionObjectd &robot =
        data->baseObject(ta->robot ? ta->index : static_cast<const ObjectTag *>(b->getUserData())->index);
    const fcl::CollisionObjectd &obstacle = ta->robot ? *b : *a;
    if (touches(robot, obstacle))
    {
        data->colliding = true;
        return true;
    }
    if (!data->uncertified)
    {
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        data->uncertified = fcl::collide(a, b, request, result) > 0;
    }
    return false;
}

}  // namespace

CollisionChecker::Certification CollisionChecker::certify(const double *q) const
{
    if (baseElements_.empty() && !elements_.empty())
        return inCollision(q) ? Certification::Colliding : Certification::Certified;
    ContextLease leased = lease();
    Context &context = *leased;
    place(context, q);
    CertifyData data;
    data.baseObject = [&](int element) -> const PlacedObject &
    {
        if (!context.basePlaced)
        {
            // A grown primitive has its base primitive's origin (buildGeometry()), so it has its pose too.
            for (std::size_t i = 0; i < baseElements_.size(); ++i)
                context.baseObjects[i]->place(context.objects[i]->getTransform());
            context.basePlaced = true;
        }
        return *context.baseObjects[static_cast<std::size_t>(element)];
    };
    for (auto &object : context.objects)
    {
        fcl_->manager.collide(object.get(), &data, certifyCallback);
        if (data.colliding)
            return Certification::Colliding;
    }
    if (settings_.selfCollision &&
        forEachCloseSelfPair(selfPairs_, linkElements_, context.objects,
                             [&](std::size_t, int ea, int eb)
                             {
                                 if (touches(data.baseObject(ea), data.baseObject(eb)))
                                     return true;
                                 if (!data.uncertified)
                                 {
                                     fcl::CollisionRequestd request;
                                     fcl::CollisionResultd result;
                                     data.uncertified =
                                         fcl::collide(context.objects[static_cast<std::size_t>(ea)].get(),
                                                      context.objects[static_cast<std::size_t>(eb)].get(), request,
                                                      result) > 0;
                                 }
                                 return false;
                             }))
        return Certification::Colliding;
    return data.uncertified ? Certification::Free : Certification::Certified;
}

bool CollisionChecker::inCollision(const double *q) const
{
    ContextLease context = lease();
    place(*context, q);
    CollideData data;
    for (auto &object : (*context).objects)
    {
        fcl_->manager.collide(object.get(), &data, collideCallback);
        if (data.hit)
            return true;
    }
    return settings_.selfCollision && selfCollide(*context, CollisionQuery{}, nullptr);
}

bool CollisionChecker::capsuleFree(const Eigen::Vector3d &from, const Eigen::Vector3d &to, double radius) const
{
    const double r = radius + settings_.padding;
    const Eigen::Vector3d axis = to - from;
    const double length = axis.norm();
    // One capsule and one sphere per thread, resized and placed for each query: this runs once per motion check
    // of a point robot, and building an fcl::CollisionObject per check (its constructor computes the AABBs)
    // was a tenth of AStar's time on the planar cases.
    struct SweepShapes
    {
        std::shared_ptr<fcl::Capsuled> capsule = std::make_shared<fcl::Capsuled>(1.0, 1.0);
        std::shared_ptr<fcl::Sphered> sphere = std::make_shared<fcl::Sphered>(1.0);
        PlacedObject capsuleObject{capsule};
        PlacedObject sphereObject{sphere};
    };
    thread_local SweepShapes shapes;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = 0.5 * (from + to);
    PlacedObject *query = &shapes.sphereObject;
    if (length > 0.0)
    {
        // FCL's capsule lies along its local z axis, centred on the origin.
        shapes.capsule->radius = r;
        shapes.capsule->lz = length;
        shapes.capsule->computeLocalAABB();
        pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length).toRotationMatrix();
        query = &shapes.capsuleObject;
    }
    else
    {
        shapes.sphere->radius = r;
        shapes.sphere->computeLocalAABB();
    }
    query->place(pose);
    CollideData data;
    fcl_->manager.collide(query, &data, collideCallback);
    return !data.hit;
}

CollisionReport CollisionChecker::check(const double *q, const CollisionQuery &query) const
{
    CollisionReport report;
    ContextLease context = lease();
    place(*context, q);
    CollideData data;
    data.obstacles = &obstacles_;
    data.robot = robot_.get();
    data.allContacts = query.allContacts;
    data.report = &report;
    data.elementLink = [this](int element)
    {
        return elements_[element].link;
    };
    for (auto &object : (*context).objects)
    {
        fcl_->manager.collide(object.get(), &data, collideCallback);
        if (data.hit && !query.allContacts)
            return report;
    }
    if (query.self && settings_.selfCollision)
        selfCollide(*context, query, &report);
    return report;
}

DistanceReport CollisionChecker::distance(const double *q) const
{
    DistanceReport out;
    out.distance = std::numeric_limits<double>::infinity();
    if (obstacles_.empty())
        return out;
    ContextLease context = lease();
    place(*context, q);
    DistanceData data;
    for (auto &object : (*context).objects)
    {
        fcl_->manager.distance(object.get(), &data, distanceCallback);
        if (data.best <= 0.0)
            break;
    }
    out.distance = data.best;
    if (data.robotTag)
    {
        out.link = robot_->links()[elements_[data.robotTag->index].link].name;
        out.obstacle = obstacles_[data.obstacleTag->index].name;
        out.pointOnLink = data.pointRobot;
        out.pointOnObstacle = data.pointObstacle;
    }
    return out;
}

double CollisionChecker::clearance(const double *q) const
{
    return distance(q).distance;
}

namespace
{

/// Everything the sampled self-collision matrix depends on, as bytes: the key of its per-process cache.
std::string selfCollisionMatrixKey(const RobotModel &robot, const CollisionSettings &settings, int samples,
                                   const std::vector<std::pair<int, int>> &candidates)
{
    const auto &links = robot.links();
    const auto &joints = robot.joints();
    std::string key;
    auto put = [&key](const auto &value)
    {
        key.append(reinterpret_cast<const char *>(&value), sizeof value);
    };
    put(settings.padding);
    put(samples);
    put(settings.selfCollisionSeed);
    for (const Link &link : links)
    {
        key += link.name;
        put(link.parent);
        put(link.joint);
        put(link.prismatic);
        put(link.mimicOf);
        put(link.mimicMultiplier);
        put(link.mimicOffset);
        for (int i = 0; i < 16; ++i)
            put(link.jointOrigin.matrix().data()[i]);
        for (int i = 0; i < 3; ++i)
            put(link.axis[i]);
        for (const LinkGeometry &g : link.collision)
        {
            put(g.shape.type);
            for (int i = 0; i < 3; ++i)
                put(g.shape.size[i]);
            put(g.shape.radius);
            put(g.shape.length);
            if (g.shape.mesh)
            {
                key += g.shape.mesh->path.string();
                put(g.shape.convexHull);
                put(g.shape.mesh->vertexCount());
                for (int i = 0; i < 3; ++i)
                {
                    put(g.shape.mesh->scale[i]);
                    put(g.shape.mesh->bounds.min()[i]);
                    put(g.shape.mesh->bounds.max()[i]);
                }
            }
            for (int i = 0; i < 16; ++i)
                put(g.origin.matrix().data()[i]);
        }
    }
    for (const JointInfo &j : joints)
    {
        put(j.continuous);
        put(j.lower);
        put(j.upper);
    }
    for (const auto &[a, b] : candidates)
    {
        put(a);
        put(b);
    }
    return key;
}

}  // namespace

void CollisionChecker::computeSelfCollisionPairs()
{
    const auto &links = robot_->links();
    const int n = static_cast<int>(links.size());

    // A link's geometric parent is its nearest ancestor that has collision geometry; links joined that way
    // are adjacent (as in MoveIt's setup assistant, links without geometry are skipped over).
    std::vector<int> geometricParent(n, -1);
    for (int l = 0; l < n; ++l)
    {
        int p = links[l].parent;
        while (p >= 0 && linkElements_[p].empty())
            p = links[p].parent;
        geometricParent[l] = p;
    }

    auto declared = [&](const std::string &a, const std::string &b)
    {
        return std::any_of(settings_.disabledPairs.begin(), settings_.disabledPairs.end(),
                           [&](const auto &p)
                           { return (p.first == a && p.second == b) || (p.first == b && p.second == a); });
    };
    for (const auto &[a, b] : settings_.disabledPairs)
        for (const std::string &name : {a, b})
            if (robot_->linkIndex(name) < 0)
                throw Error("self-collision: disabled pair names link '" + name + "', which robot '" + robot_->name() +
                            "' does not have");

    std::vector<std::pair<int, int>> candidates;
    for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b)
        {
            if (linkElements_[a].empty() || linkElements_[b].empty())
                continue;
            if (geometricParent[a] == b || geometricParent[b] == a)
            {
                disabledPairs_.push_back({links[a].name, links[b].name, DisabledReason::Adjacent});
                continue;
            }
            if (declared(links[a].name, links[b].name))
            {
                disabledPairs_.push_back({links[a].name, links[b].name, DisabledReason::Declared});
                continue;
            }
            candidates.push_back({a, b});
        }
    if (candidates.empty() || robot_->dof() == 0 || !settings_.sampleMatrix)
    {
        selfPairs_ = candidates;
        return;
    }

    // Sample configurations uniformly within the limits, with a fixed seed, and count contacts per pair. The
    // counts depend only on the robot's geometry and these settings, and sampling costs ~50 ms for the 5250,
    // which a desktop app rebuilding its problem on every edit would pay again and again: they are kept per
    // process, keyed by everything that enters them.
    const auto &joints = robot_->joints();
    const int samples = std::max(1, settings_.selfCollisionSamples);
    const std::string key = selfCollisionMatrixKey(*robot_, settings_, samples, candidates);
    static std::mutex cacheMutex;
    static std::map<std::string, std::vector<int>> cache;
    std::vector<int> hits;
    {
        std::lock_guard<std::mutex> lock(cacheMutex);
        if (auto it = cache.find(key); it != cache.end())
            hits = it->second;
    }
    if (hits.empty())
    {
        hits.assign(candidates.size(), 0);
        std::mt19937 rng(settings_.selfCollisionSeed);
        std::vector<double> q(joints.size());
        ContextLease context = lease();
        for (int s = 0; s < samples; ++s)
        {
            for (std::size_t j = 0; j < joints.size(); ++j)
            {
                double lo = joints[j].continuous ? -M_PI : joints[j].lower;
                double hi = joints[j].continuous ? M_PI : joints[j].upper;
                q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
            }
            place(*context, q.data());
            for (std::size_t c = 0; c < candidates.size(); ++c)
            {
                selfPairs_ = {candidates[c]};
                CollisionQuery query;
                if (selfCollide(*context, query, nullptr))
                    ++hits[c];
            }
        }
        std::lock_guard<std::mutex> lock(cacheMutex);
        if (cache.size() >= 64)  // a handful of robots in practice; bounded all the same
            cache.clear();
        cache.emplace(key, hits);
    }
    selfPairs_.clear();
    for (std::size_t c = 0; c < candidates.size(); ++c)
    {
        const auto [a, b] = candidates[c];
        if (hits[c] == 0)
            disabledPairs_.push_back({links[a].name, links[b].name, DisabledReason::Never});
        else if (hits[c] == samples)
            disabledPairs_.push_back({links[a].name, links[b].name, DisabledReason::Always});
        else
            selfPairs_.push_back(candidates[c]);
    }
}

}  // namespace pathlab::core
