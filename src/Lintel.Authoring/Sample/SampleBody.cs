using System.Numerics;
using Lintel.Dat;
using Lintel.Dat.Records;

namespace Lintel.Authoring.Sample;

/// <summary>
/// Setup 0x02000001, the human, shaped as retail's: its collision numbers are the retail human's (two spheres of
/// radius 0.48 at z 0.475 and 1.35, no cylinders, height 1.835, radius 0.6788225, step-up 0.6, step-down 1.5), and it
/// has a small body of parts — 15 drawing-only box GfxObjs (0x01000C01–0x01000C09, left and right limbs sharing one
/// model) with default scales and a motion-free rest pose (the Default and Resting placements agree). Creatures in
/// retail collide by their spheres, never by their parts, so the parts carry no physics polygons.
/// </summary>
internal static class SampleBody
{
    public const float FootCenter = 0.475f;
    public const float HeadCenter = 1.35f;
    public const float SphereRadius = 0.48f;
    public const float Height = 1.835f;
    public const float Radius = 0.6788225f;
    public const float StepUpHeight = 0.6f;
    public const float StepDownHeight = 1.5f;

    /// <summary>
    /// How far the origin (the foot) of the human resting on a surface with normal z <paramref name="normalZ"/> sits
    /// above the surface point under it: the foot sphere touches the plane r / n.z above it, less its centre's height.
    /// </summary>
    public static float RestLift(float normalZ) => SphereRadius / normalZ - FootCenter;

    public const uint Skin = 0x08000170, Tunic = 0x08000171, Breeches = 0x08000172;

    private const uint Pelvis = 0x01000C01, Torso = 0x01000C02, Head = 0x01000C03, UpperArm = 0x01000C04, Forearm = 0x01000C05,
        Hand = 0x01000C06, Thigh = 0x01000C07, Shin = 0x01000C08, Foot = 0x01000C09;

    private static Box3 Box(float x0, float y0, float z0, float x1, float y1, float z1) => new(new Vector3(x0, y0, z0), new Vector3(x1, y1, z1));

    /// <summary>The part models, each in its own space with the origin at its joint (limbs hang down from it).</summary>
    public static IEnumerable<GfxObj> Parts()
    {
        yield return Props.Box(Pelvis, Box(-0.17f, -0.1f, -0.12f, 0.17f, 0.1f, 0.08f), Breeches, collides: false);
        yield return Props.Box(Torso, Box(-0.2f, -0.12f, 0, 0.2f, 0.12f, 0.48f), Tunic, collides: false);
        yield return Props.Box(Head, Box(-0.1f, -0.12f, 0, 0.1f, 0.12f, 0.26f), Skin, collides: false);
        yield return Props.Box(UpperArm, Box(-0.05f, -0.05f, -0.3f, 0.05f, 0.05f, 0), Tunic, collides: false);
        yield return Props.Box(Forearm, Box(-0.045f, -0.045f, -0.27f, 0.045f, 0.045f, 0), Skin, collides: false);
        yield return Props.Box(Hand, Box(-0.04f, -0.025f, -0.1f, 0.04f, 0.025f, 0), Skin, collides: false);
        yield return Props.Box(Thigh, Box(-0.08f, -0.08f, -0.43f, 0.08f, 0.08f, 0), Breeches, collides: false);
        yield return Props.Box(Shin, Box(-0.06f, -0.06f, -0.4f, 0.06f, 0.06f, 0), Breeches, collides: false);
        yield return Props.Box(Foot, Box(-0.05f, -0.05f, 0, 0.05f, 0.2f, 0.07f), Tunic, collides: false);
    }

    /// <summary>The parts in Setup order with their rest frames (object space: z up, facing +y).</summary>
    private static readonly (uint Model, Vector3 At)[] Layout =
    [
        (Pelvis, new(0, 0, 0.95f)),
        (Torso, new(0, 0, 1.03f)),
        (Head, new(0, 0, 1.54f)),
        (UpperArm, new(-0.26f, 0, 1.48f)),
        (Forearm, new(-0.26f, 0, 1.18f)),
        (Hand, new(-0.26f, 0, 0.91f)),
        (UpperArm, new(0.26f, 0, 1.48f)),
        (Forearm, new(0.26f, 0, 1.18f)),
        (Hand, new(0.26f, 0, 0.91f)),
        (Thigh, new(-0.1f, 0, 0.9f)),
        (Shin, new(-0.1f, 0, 0.47f)),
        (Foot, new(-0.1f, -0.05f, 0)),
        (Thigh, new(0.1f, 0, 0.9f)),
        (Shin, new(0.1f, 0, 0.47f)),
        (Foot, new(0.1f, -0.05f, 0)),
    ];

    public static Setup Setup()
    {
        var frames = Layout.Select(p => new Frame(p.At, Quaternion.Identity)).ToList();
        var centre = new Vector3(0, 0, (Height - (SphereRadius - FootCenter)) / 2);
        return new Setup
        {
            Id = SampleIds.BodySetup,
            Flags = SetupFlags.HasDefaultScale,
            Parts = [.. Layout.Select(p => p.Model)],
            DefaultScales = [.. Layout.Select(_ => Vector3.One)],
            PlacementFrames =
            [
                new PlacementFrame { Placement = 0, AnimationFrame = new AnimationFrame { Frames = [.. frames] } },
                new PlacementFrame { Placement = World.Cells.SetupRest.RestingPlacement, AnimationFrame = new AnimationFrame { Frames = [.. frames] } },
            ],
            Spheres = [new DatSphere(new Vector3(0, 0, FootCenter), SphereRadius), new DatSphere(new Vector3(0, 0, HeadCenter), SphereRadius)],
            Height = Height,
            Radius = Radius,
            StepUpHeight = StepUpHeight,
            StepDownHeight = StepDownHeight,
            SortingSphere = new DatSphere(centre, 0.95f),
            SelectionSphere = new DatSphere(centre, 0.95f),
        };
    }
}
