// makeMannequin's body: closed, manifold, outward, of plausible size; landmarks on the skin;
// segment frames as METHOD.md defines them; the files read back.
#include "bodySegments.hpp"
#include "dictionaryIO.hpp"
#include "mannequin.hpp"
#include "kinematicsSettings.hpp"
#include "meshImplicitSurface.hpp"
#include "scullingMotion.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <utility>

using namespace aqua;

namespace
{

const TriSurface& coarseBody(const Mannequin& m)
{
    static const TriSurface body = meshImplicitSurface(
        ImplicitSurface{[&](const Vector& x) { return m.value(x); }, m.inside(), m.boundingRadius()}, 6000);
    return body;
}

const Mannequin& defaultMannequin()
{
    static const Mannequin m{MannequinParameters{}};
    return m;
}

} // namespace

TEST(Mannequin, watertightManifoldOutward)
{
    const TriSurface& body = coarseBody(defaultMannequin());
    const SurfaceTopology t = surfaceTopology(body);
    EXPECT_TRUE(t.closedManifoldOriented()) << t.nBoundaryEdges << " boundary, " << t.nNonManifoldEdges
                                            << " non-manifold, " << t.nMisorientedEdges << " misoriented";
    EXPECT_EQ(t.nComponents, 1);
    EXPECT_GT(volumeIntegrals(body).volume, 0);
    EXPECT_GT(body.triangles.size(), 4000u);
    EXPECT_LT(body.triangles.size(), 9000u);
    // Every point on the implicit surface (to the mesher's accuracy).
    double worst = 0;
    for (const Vector& p : body.points) worst = std::max(worst, std::abs(defaultMannequin().value(p)));
    EXPECT_LT(worst, 1e-4);
}

TEST(Mannequin, plausibleSizeAndSegments)
{
    const Mannequin& m = defaultMannequin();
    const TriSurface& body = coarseBody(m);
    const BodySegments seg(body, segmentChain(m.skeleton()));
    // Trunk to the pelvis with neck stub and one arm of a 75 kg man: a few tens of litres.
    EXPECT_GT(seg.body().volume, 0.025);
    EXPECT_LT(seg.body().volume, 0.06);
    // Arm segments: upper arm ~1.5-2.5 L, forearm ~0.8-1.5 L, hand ~0.2-0.6 L (Winter's mass
    // fractions 2.8 %, 1.6 %, 0.6 % of 75 kg at ~1.1 kg/L).
    EXPECT_GT(seg.segments()[1].volume, 1.2e-3);
    EXPECT_LT(seg.segments()[1].volume, 2.8e-3);
    EXPECT_GT(seg.segments()[2].volume, 0.6e-3);
    EXPECT_LT(seg.segments()[2].volume, 1.6e-3);
    EXPECT_GT(seg.segments()[3].volume, 0.15e-3);
    EXPECT_LT(seg.segments()[3].volume, 0.7e-3);
    double sum = 0;
    for (const auto& v : seg.segments()) sum += v.volume;
    EXPECT_NEAR(sum, seg.body().volume, 1e-12);
    // The hand's centre of buoyancy lies between the wrist and the fingertip.
    const Vector c = seg.segments()[3].centre();
    const Vector w{m.skeleton().wrist.x(), m.skeleton().wrist.y(), m.skeleton().wrist.z()};
    const Vector f{m.skeleton().handEnd.x(), m.skeleton().handEnd.y(), m.skeleton().handEnd.z()};
    const double s = dot(c - w, f - w) / magSqr(f - w);
    EXPECT_GT(s, 0.2);
    EXPECT_LT(s, 0.7);
}

TEST(Mannequin, segmentVolumesDoNotDependOnTheArmsPose)
{
    // The arm's segments are the same body parts in every rest pose: with the shoulder's plane
    // bisecting the humerus and IJ's direction, a lowered arm's plane ran down through the
    // trunk's side and the upper arm took the lower trunk's front (9.9 L at 60 degrees of
    // elevation, measured); shoulderProximalReference() turns the trunk's direction down with it.
    auto volumes = [](double elevationDeg)
    {
        MannequinParameters p;
        p.elevation = elevationDeg * M_PI / 180;
        const Mannequin m{p};
        const TriSurface body = meshImplicitSurface(
            ImplicitSurface{[&](const Vector& x) { return m.value(x); }, m.inside(), m.boundingRadius()}, 6000);
        const BodySegments seg(body, segmentChain(m.skeleton()));
        return std::array<double, 4>{seg.segments()[0].volume, seg.segments()[1].volume, seg.segments()[2].volume,
                                     seg.segments()[3].volume};
    };
    const std::array<double, 4> rest = volumes(90);
    for (const double e : {20.0, 40.0, 60.0, 75.0, 150.0, 180.0})
    {
        const std::array<double, 4> v = volumes(e);
        std::cout << "elevation " << e << " deg: upper arm " << v[1] * 1e3 << " L, forearm " << v[2] * 1e3 << " L, hand "
                  << v[3] * 1e3 << " L (90 deg: " << rest[1] * 1e3 << ", " << rest[2] * 1e3 << ", " << rest[3] * 1e3 << ")\n";
        EXPECT_NEAR(v[1], rest[1], 0.1 * rest[1]) << e;
        for (int s : {2, 3}) EXPECT_NEAR(v[std::size_t(s)], rest[std::size_t(s)], 0.05 * rest[std::size_t(s)]) << e << ' ' << s;
    }
    // IJ itself while the humerus is above the thorax's horizontal; at 90 degrees of elevation
    // from the vertical the humerus is 1.6 degrees below it (the mannequin's thorax frame leans
    // back 1.85 degrees), and IJ's direction turns by 3.5 times that
    MannequinParameters raised;
    raised.elevation = 120 * M_PI / 180;
    const Skeleton up = Mannequin{raised}.skeleton();
    EXPECT_EQ(shoulderProximalReference(up), up.thoraxOrigin);
    const Skeleton sk = Mannequin{MannequinParameters{}}.skeleton();
    const Vector3d a = sk.thoraxOrigin - sk.shoulder, b = shoulderProximalReference(sk) - sk.shoulder;
    const double turn = std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0)) * 180 / M_PI;
    std::cout << "elevation 90 deg: the trunk's direction from the shoulder turned " << turn << " deg from IJ's\n";
    EXPECT_LT(turn, 7.0);
    EXPECT_NEAR(b.norm(), a.norm(), 1e-12);
}

TEST(Mannequin, elbowFlexedTowardsThePalm)
{
    // The rest pose of the sculling tutorial: the forearm turned by 30 degrees about the arm's
    // lateral axis, towards the palm; the humerus, the segment lengths and volumes stay.
    MannequinParameters p;
    p.elevation = 80 * M_PI / 180;
    p.planeAngle = 60 * M_PI / 180;
    MannequinParameters flexed = p;
    flexed.elbowFlexion = 30 * M_PI / 180;
    const Mannequin straight{p}, bent{flexed};
    const Skeleton& a = straight.skeleton();
    const Skeleton& b = bent.skeleton();
    EXPECT_LT((a.elbow - b.elbow).norm(), 1e-9);
    const Vector3d humerus = (b.elbow - b.shoulder).normalized(), forearm = (b.wrist - b.elbow).normalized();
    EXPECT_NEAR(std::acos(humerus.dot(forearm)) * 180 / M_PI, 30, 0.5);
    EXPECT_NEAR((b.wrist - b.elbow).norm(), (a.wrist - a.elbow).norm(), 1e-3);
    EXPECT_NEAR((b.handEnd - b.wrist).norm(), (a.handEnd - a.wrist).norm(), 1e-3);
    // towards the palm: the forearm leaves the straight arm's line on the palm's side (the
    // straight hand's palm faces away from M3, on its back)
    auto eigen = [](const Vector& v) { return Vector3d(v.x, v.y, v.z); };
    const Vector3d palm = -(eigen(straight.landmarks().at("M3")) - 0.5 * (a.wrist + a.handEnd)).normalized();
    EXPECT_GT((b.wrist - a.wrist).dot(palm), 0.05);
    // the flexion axis is lateral: the epicondyles' line is normal to the plane of the bend
    const Vector3d epicondyles = eigen(bent.landmarks().at("EL") - bent.landmarks().at("EM")).normalized();
    EXPECT_LT(std::abs(epicondyles.dot(humerus)), 1e-9);
    EXPECT_LT(std::abs(epicondyles.dot(forearm)), 1e-9);
    // the analytic sculling's hinge is that line, straight or flexed
    for (const Mannequin* m : {&straight, &bent})
    {
        const Vector3d line = eigen(m->landmarks().at("EL") - m->landmarks().at("EM")).normalized();
        const Vector3d hinge = ScullingMotion(m->skeleton(), ScullingParameters{}).flexionAxis();
        const double angle = std::acos(std::min(1.0, std::abs(hinge.dot(line)))) * 180 / M_PI;
        std::cout << "the sculling's elbow hinge is " << angle << " deg from the epicondyles' line\n";
        EXPECT_LT(angle, 1e-3);
    }
    // the segments keep their volumes (the upper arm within 10 %, forearm and hand within 5 %)
    auto volumes = [](const Mannequin& m)
    {
        const TriSurface body = meshImplicitSurface(
            ImplicitSurface{[&](const Vector& x) { return m.value(x); }, m.inside(), m.boundingRadius()}, 6000);
        const BodySegments seg(body, segmentChain(m.skeleton()));
        return std::array<double, 3>{seg.segments()[1].volume, seg.segments()[2].volume, seg.segments()[3].volume};
    };
    const std::array<double, 3> va = volumes(straight), vb = volumes(bent);
    std::cout << "elbow flexed 30 deg: upper arm " << vb[0] * 1e3 << " L, forearm " << vb[1] * 1e3 << " L, hand " << vb[2] * 1e3
              << " L (straight: " << va[0] * 1e3 << ", " << va[1] * 1e3 << ", " << va[2] * 1e3 << ")\n";
    EXPECT_NEAR(vb[0], va[0], 0.1 * va[0]);
    EXPECT_NEAR(vb[1], va[1], 0.05 * va[1]);
    EXPECT_NEAR(vb[2], va[2], 0.05 * va[2]);
    MannequinParameters tooMuch = p;
    tooMuch.elbowFlexion = 130 * M_PI / 180;
    EXPECT_THROW(Mannequin{tooMuch}, FatalError);
}

TEST(Mannequin, armTurnedAboutTheHumerus)
{
    // -axialRotation: the arm turned about the humerus's line, right-handed about its distal
    // direction (as the sculling motion's axialRotation); the joint centres stay, the wrist's
    // RS-US line turns by the angle.
    MannequinParameters p;
    p.elevation = 80 * M_PI / 180;
    p.planeAngle = 60 * M_PI / 180;
    MannequinParameters turned = p;
    turned.axialRotation = -120 * M_PI / 180;
    const Mannequin a{p}, b{turned};
    auto eigen = [](const Vector& v) { return Vector3d(v.x, v.y, v.z); };
    for (const auto& [x, y] : {std::pair{a.skeleton().elbow, b.skeleton().elbow}, {a.skeleton().wrist, b.skeleton().wrist}})
    {
        EXPECT_LT((x - y).norm(), 1e-3);    // the wrist centre: the mean of RS and US on the skin
    }
    const Vector3d u = (a.skeleton().elbow - a.skeleton().shoulder).normalized();
    const Vector3d r0 = eigen(a.landmarks().at("RS") - a.landmarks().at("US")).normalized();
    const Vector3d r1 = eigen(b.landmarks().at("RS") - b.landmarks().at("US")).normalized();
    EXPECT_LT(std::abs(r0.dot(u)), 1e-9);
    const double angle = std::atan2(r0.cross(r1).dot(u), r0.dot(r1)) * 180 / M_PI;
    EXPECT_NEAR(angle, -120, 1e-6);
    MannequinParameters tooMuch = p;
    tooMuch.axialRotation = 4;
    EXPECT_THROW(Mannequin{tooMuch}, FatalError);
}

TEST(Mannequin, landmarksOnTheSkinAndFramesAsMethodSays)
{
    const Mannequin& m = defaultMannequin();
    for (const std::string& name : landmarkNames())
    {
        ASSERT_TRUE(m.landmarks().count(name)) << name;
        if (name != "GH") { EXPECT_NEAR(m.value(m.landmarks().at(name)), 0, 1e-9) << name; }
    }
    EXPECT_LT(m.value(m.landmarks().at("GH")), 0);
    // Anthropometry: fingertip to glenohumeral centre = upper arm + forearm + hand
    // (0.186 + 0.146 + 0.108) H, within the skin's offsets.
    const Vector gh = m.landmarks().at("GH"), ft = m.landmarks().at("FT");
    EXPECT_NEAR(mag(ft - gh), 0.44 * 1.8, 0.03);
    // Rest pose: the humerus at 90 deg elevation in the plane 30 deg from sagittal.
    const Vector3d u = (m.skeleton().elbow - m.skeleton().shoulder).normalized();
    EXPECT_NEAR(u.y(), 0, 1e-3);
    EXPECT_NEAR(std::atan2(u.z(), u.x()) * 180 / M_PI, 30, 1);
    // Frames: orthonormal, right-handed, thorax upright facing +X.
    ASSERT_TRUE(m.skeleton().frames.has_value());
    for (const Pose& M : *m.skeleton().frames)
    {
        const Matrix3d R = M.block<3, 3>(0, 0);
        EXPECT_LT((R.transpose() * R - Matrix3d::Identity()).norm(), 1e-9);
        EXPECT_NEAR(R.determinant(), 1, 1e-9);
    }
    const Matrix3d Rt = (*m.skeleton().frames)[0].block<3, 3>(0, 0);
    EXPECT_GT(Rt(1, 1), 0.95);      // thorax Y up
    EXPECT_GT(Rt(0, 0), 0.95);      // thorax X anterior
}

TEST(Mannequin, femaleAndLighterAreSmaller)
{
    MannequinParameters p;
    p.height = 1.65;
    p.mass = 58;
    p.female = true;
    const Mannequin small(p);
    const Mannequin& big = defaultMannequin();
    const Vector probe = big.inside() + Vector{0, 0, 0.16};   // just inside the man's chest wall
    EXPECT_LT(big.value(probe), 0);
    EXPECT_GT(small.value(probe * (1.65 / 1.8)), big.value(probe));
}

TEST(Mannequin, filesReadBackAndOldSkeletonsStillRead)
{
    test::TempDir dir;
    const Mannequin& m = defaultMannequin();
    writeMannequinFiles(dir.path(), m, coarseBody(m));
    const Skeleton sk = readSkeleton(readDictionary(dir / "constant/skeleton"));
    ASSERT_TRUE(sk.frames.has_value());
    for (int s = 0; s < nSegments; ++s)
    {
        EXPECT_LT(((*sk.frames)[s] - (*m.skeleton().frames)[s]).norm(), 1e-8) << s;
        EXPECT_LT((restPoses(sk)[s] - (*m.skeleton().frames)[s]).norm(), 1e-8) << s;
    }
    EXPECT_LT((sk.elbow - m.skeleton().elbow).norm(), 1e-9);
    const auto L = readLandmarks(readDictionary(dir / "constant/landmarks"));
    EXPECT_EQ(L.size(), 13u);
    EXPECT_LT((L.at("FT") - sk.handEnd).norm(), 1e-9);

    // A skeleton without the segments block (the older format) reads, frames from joints.
    test::writeText(dir / "old", "thoraxOrigin (0 1.45 0);\njoints { shoulder (0 1.40 0.18); elbow (0 1.10 0.18);"
                                 " wrist (0 0.85 0.18); handEnd (0 0.66 0.18); }\n");
    const Skeleton old = readSkeleton(readDictionary(dir / "old"));
    EXPECT_FALSE(old.frames.has_value());
    EXPECT_NEAR(restPoses(old)[1](1, 3), 1.40, 1e-12);
    // A missing landmark is a FatalIOError naming it.
    test::writeText(dir / "badLandmarks", "IJ (0 0 0);\n");
    try
    {
        readLandmarks(readDictionary(dir / "badLandmarks"));
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_NE(std::string(e.what()).find("PX"), std::string::npos) << e.what();
    }
}
