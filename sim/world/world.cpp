#include "sim/world/world.hpp"

#include <btBulletDynamicsCommon.h>

#include <cmath>

namespace spotkick::sim {

namespace {

// Collision groups: the ball meets everything; nothing else needs to meet anything else.
constexpr int kStatic = 1, kBall = 2, kKicker = 4, kKeeper = 8;
// Body user indices, to tell contacts apart.
constexpr int kTagStatic = 0, kTagBall = 1, kTagKicker = 2, kTagKeeper = 3;
constexpr double kGravityMps2 = 9.81;  // the world's gravity, also the rolling resistance's

btTransform to_bt(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d r = t.linear();
  const btMatrix3x3 basis(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1),
                          r(2, 2));
  return btTransform(basis,
                     btVector3(t.translation().x(), t.translation().y(), t.translation().z()));
}

Eigen::Vector3d to_eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

struct World::Bullet {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMotionState>> motion_states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  btRigidBody* ball = nullptr;
  std::vector<btRigidBody*> kicker_links;  // indexed like the model's links; null: no shape
  std::vector<btRigidBody*> keeper_links;

  ~Bullet() {
    for (auto& b : bodies) world.removeRigidBody(b.get());
  }

  btCollisionShape* keep(btCollisionShape* s) {
    shapes.emplace_back(s);
    return s;
  }

  // Adds a body: MASS 0 is static unless KINEMATIC.
  btRigidBody* add(btCollisionShape* shape, const btTransform& pose, double mass, int tag,
                   int group, int mask, bool kinematic = false) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(mass, inertia);
    motion_states.push_back(std::make_unique<btDefaultMotionState>(pose));
    btRigidBody::btRigidBodyConstructionInfo info(mass, motion_states.back().get(), shape, inertia);
    bodies.push_back(std::make_unique<btRigidBody>(info));
    btRigidBody* body = bodies.back().get();
    body->setUserIndex(tag);
    if (kinematic) {
      body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
      body->setActivationState(DISABLE_DEACTIVATION);
    }
    world.addRigidBody(body, group, mask);
    return body;
  }

  // One kinematic compound body per link of MODEL that has collision shapes, at
  // WORLD_FROM_LINK; the result is indexed like the model's links (null: no shape).
  std::vector<btRigidBody*> add_robot(const robot::RobotModel& model,
                                      const std::vector<Eigen::Isometry3d>& world_from_link,
                                      int tag, int group, double friction, double restitution) {
    std::vector<btRigidBody*> links(model.links().size(), nullptr);
    for (size_t i = 0; i < model.links().size(); ++i) {
      const robot::Link& link = model.links()[i];
      if (link.collisions.empty()) continue;
      auto* compound = static_cast<btCompoundShape*>(keep(new btCompoundShape()));
      for (const robot::Shape& c : link.collisions) {
        btCollisionShape* child = nullptr;
        switch (c.type) {
          case robot::ShapeType::box:
            child = new btBoxShape(btVector3(c.size.x() / 2, c.size.y() / 2, c.size.z() / 2));
            break;
          case robot::ShapeType::cylinder:
            child = new btCylinderShapeZ(btVector3(c.size.x(), c.size.x(), c.size.z() / 2));
            break;
          case robot::ShapeType::sphere:
            child = new btSphereShape(c.size.x());
            break;
        }
        compound->addChildShape(to_bt(c.link_from_shape), keep(child));
      }
      btRigidBody* b = add(compound, to_bt(world_from_link[i]), 0.0, tag, group, kBall, true);
      b->setFriction(friction);
      b->setRestitution(restitution);
      links[i] = b;
    }
    return links;
  }

  static void move(const std::vector<btRigidBody*>& bodies,
                   const std::vector<Eigen::Isometry3d>& world_from_link) {
    for (size_t i = 0; i < bodies.size(); ++i)
      if (btRigidBody* b = bodies[i])
        b->getMotionState()->setWorldTransform(to_bt(world_from_link[i]));
  }

  void add_static_box(const Eigen::Vector3d& size, const Eigen::Vector3d& centre, double friction,
                      double restitution) {
    btCollisionShape* s = keep(new btBoxShape(btVector3(size.x() / 2, size.y() / 2, size.z() / 2)));
    btRigidBody* b = add(
        s, btTransform(btQuaternion::getIdentity(), btVector3(centre.x(), centre.y(), centre.z())),
        0.0, kTagStatic, kStatic, kBall);
    b->setFriction(friction);
    b->setRestitution(restitution);
  }
};

World::World(const FieldDef& field, const GoalDef& goal, const BallDef& bd,
             const robot::RobotModel& model, const std::vector<Eigen::Isometry3d>& kicker_links,
             const std::vector<Eigen::Isometry3d>& keeper_links)
    : bt_(std::make_unique<Bullet>()) {
  btDiscreteDynamicsWorld& w = bt_->world;
  w.setGravity(btVector3(0, 0, -kGravityMps2));
  w.getDispatchInfo().m_deterministicOverlappingPairs = true;
  // Push penetrations apart by split impulse only: Baumgarte (erp * depth / dt, Bullet's
  // default for depths under 4 cm) would throw the ball back out of the net at metres a second.
  w.getSolverInfo().m_splitImpulsePenetrationThreshold = 0;

  // Ground: friction and restitution 1 so the ball's own coefficients set the combined
  // values (Bullet multiplies restitutions); it collides with the ball only.
  btRigidBody* ground = bt_->add(bt_->keep(new btStaticPlaneShape(btVector3(0, 0, 1), 0)),
                                 btTransform::getIdentity(), 0.0, kTagStatic, kStatic, kBall);
  ground->setFriction(1.0);
  ground->setRestitution(1.0);

  // Goal: posts and crossbar (cylinders behind the line), net as thin boxes.
  const double gx = goal_line_x(field);
  const double r = 0.5 * goal.post_diameter_m;
  const double hw = 0.5 * goal.width_m;
  const double top = goal.height_m + goal.post_diameter_m;
  for (int side : {-1, 1}) {
    btCollisionShape* post = bt_->keep(new btCylinderShapeZ(btVector3(r, r, 0.5 * top)));
    const Eigen::Vector2d axis = post_axis_xy(field, goal, side);
    btRigidBody* b = bt_->add(
        post, btTransform(btQuaternion::getIdentity(), btVector3(axis.x(), axis.y(), 0.5 * top)),
        0.0, kTagStatic, kStatic, kBall);
    b->setRestitution(0.6);
  }
  btCollisionShape* bar = bt_->keep(new btCylinderShape(btVector3(r, hw + 2 * r, r)));  // along y
  bt_->add(bar, btTransform(btQuaternion::getIdentity(), btVector3(gx + r, 0, goal.height_m + r)),
           0.0, kTagStatic, kStatic, kBall)
      ->setRestitution(0.6);
  const double d = goal.depth_m, t = 0.02;
  // The net swallows the ball: no bounce and no grip (a stiff, rough box would spin it back out).
  bt_->add_static_box({t, goal.width_m + 4 * r, top}, {gx + d + t / 2, 0, top / 2}, 0.0, 0.0);
  for (double side : {-1.0, 1.0})
    bt_->add_static_box({d, t, top}, {gx + d / 2, side * (hw + 2 * r + t / 2), top / 2}, 0.0, 0.0);
  bt_->add_static_box({d, goal.width_m + 4 * r, t}, {gx + d / 2, 0, top + t / 2}, 0.0, 0.0);

  // Ball: dynamic sphere with rolling and spinning friction and continuous collision.
  bt_->ball = bt_->add(
      bt_->keep(new btSphereShape(bd.radius_m)),
      btTransform(btQuaternion::getIdentity(), btVector3(bd.spot.x(), bd.spot.y(), bd.radius_m)),
      bd.mass_kg, kTagBall, kBall, kStatic | kKicker | kKeeper);
  bt_->ball->setFriction(bd.friction);
  // Bullet's own rolling friction clamps the resistance about the ground's two tangent axes
  // separately (a square, not a circle: btPlaneSpace1 of the normal gives world x and y), so
  // a ball rolling off an axis loses its smaller velocity component first and curves onto
  // the axis (a 5 degree shot at 3.4 m/s ran straight along x after ~1.5 m). The same
  // torque mu_r m g is applied here instead, about the axis the ball rolls on
  // (resist_rolling); Bullet keeps it for nothing else the ball touches.
  bt_->ball->setRollingFriction(0.0);
  rolling_friction_m_ = bd.rolling_friction;
  ball_radius_m_ = bd.radius_m;
  bt_->ball->setSpinningFriction(bd.spinning_friction);
  bt_->ball->setRestitution(bd.restitution);
  bt_->ball->setCcdMotionThreshold(0.5 * bd.radius_m);
  bt_->ball->setCcdSweptSphereRadius(0.9 * bd.radius_m);
  bt_->ball->setActivationState(DISABLE_DEACTIVATION);

  // The kicker's feet grip and spring like its boots; the keeper's body gives more.
  bt_->kicker_links = bt_->add_robot(model, kicker_links, kTagKicker, kKicker, 0.8, 0.6);
  if (!keeper_links.empty())
    bt_->keeper_links = bt_->add_robot(model, keeper_links, kTagKeeper, kKeeper, 0.5, 0.3);
}

World::~World() = default;

void World::set_kicker_links(const std::vector<Eigen::Isometry3d>& world_from_link) {
  Bullet::move(bt_->kicker_links, world_from_link);
}

void World::set_keeper_links(const std::vector<Eigen::Isometry3d>& world_from_link) {
  Bullet::move(bt_->keeper_links, world_from_link);
}

void World::resist_rolling(double dt) {
  btRigidBody* b = bt_->ball;
  // On the carpet (its centre within 2 mm of resting height), not in the air.
  if (b->getWorldTransform().getOrigin().z() > ball_radius_m_ + 0.002) return;
  btVector3 w = b->getAngularVelocity();
  w.setZ(0);  // spinning about the vertical is the spinning friction's
  const double wn = w.length();
  if (wn == 0.0 || rolling_friction_m_ == 0.0) return;
  // The impulse Bullet's row would give (mu_r times the step's normal impulse m g dt), but
  // no more than stops the rolling.
  const double limit = rolling_friction_m_ * kGravityMps2 * dt / b->getInvMass();
  const double stop = wn / b->getInvInertiaDiagLocal().x();  // a sphere: isotropic inertia
  b->applyTorqueImpulse(-w / wn * std::min(limit, stop));
}

void World::step(double dt) {
  resist_rolling(dt);
  bt_->world.stepSimulation(dt, 1, dt);
  touched_keeper_ = touched_kicker_ = false;
  const int n = bt_->dispatcher.getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m = bt_->dispatcher.getManifoldByIndexInternal(i);
    const int a = m->getBody0()->getUserIndex(), b = m->getBody1()->getUserIndex();
    if (a != kTagBall && b != kTagBall) continue;
    bool touching = false;
    for (int c = 0; c < m->getNumContacts(); ++c)
      touching = touching || m->getContactPoint(c).getDistance() <= 1e-3;
    if (!touching) continue;
    const int other = a == kTagBall ? b : a;
    touched_keeper_ = touched_keeper_ || other == kTagKeeper;
    touched_kicker_ = touched_kicker_ || other == kTagKicker;
  }
}

BallState World::ball() const {
  BallState s;
  const btTransform& t = bt_->ball->getWorldTransform();
  s.position = to_eigen(t.getOrigin());
  const btQuaternion q = t.getRotation();
  s.orientation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
  s.velocity = to_eigen(bt_->ball->getLinearVelocity());
  s.angular_velocity = to_eigen(bt_->ball->getAngularVelocity());
  return s;
}

void World::set_ball(const Eigen::Vector3d& p, const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  btTransform t(btQuaternion::getIdentity(), btVector3(p.x(), p.y(), p.z()));
  bt_->ball->setWorldTransform(t);
  bt_->ball->getMotionState()->setWorldTransform(t);
  bt_->ball->setLinearVelocity(btVector3(v.x(), v.y(), v.z()));
  bt_->ball->setAngularVelocity(btVector3(w.x(), w.y(), w.z()));
}

}  // namespace spotkick::sim
