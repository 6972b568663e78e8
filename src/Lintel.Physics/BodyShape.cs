using System.Numerics;
using Lintel.Dat.Records;

namespace Lintel.Physics;

/// <summary>
/// The collision shape of a body, read from its Setup: up to two spheres (foot first), step-up and step-down
/// heights. Nothing here is a hard-coded person: a user's own Setup gives its own numbers.
/// </summary>
public sealed record BodyShape(Sphere[] Spheres, float StepUpHeight, float StepDownHeight, float Height, float Radius)
{
    /// <summary>Retail's dummy sphere for objects whose Setup has none.</summary>
    public static readonly Sphere DummySphere = new(new Vector3(0, 0, 0.1f), 0.1f);

    /// <summary>The Setup (0x02……) the shape was read from, which is also what draws the body; 0 when made by hand.</summary>
    public uint SetupId { get; init; }

    /// <summary>
    /// The shape of the body a Setup record describes: its first two spheres (retail's foot and head; a Setup with none
    /// gets <see cref="DummySphere"/>), its step-up and step-down heights, height and radius. Retail's human is Setup
    /// 0x02000001 in client_portal.dat:
    /// <code>
    /// var human = BodyShape.FromSetup(source.Records.Get&lt;Setup&gt;(0x02000001));
    /// var body = new PhysicsBody(graph, human);
    /// </code>
    /// <c>Records.Get&lt;Setup&gt;</c> of an id that is not a Setup (0x02……), or that is not in the dat, is a
    /// <see cref="Lintel.World.WorldDataException"/> naming what the id is.
    /// </summary>
    /// <exception cref="ArgumentException">A sphere's radius is not positive and finite, or its centre is not finite.</exception>
    public static BodyShape FromSetup(Setup setup)
    {
        ArgumentNullException.ThrowIfNull(setup);
        var spheres = setup.Spheres.Count == 0
            ? new[] { DummySphere }
            : setup.Spheres.Take(2).Select(s => new Sphere(s.Center, s.Radius)).ToArray();
        foreach (var s in spheres)
            if (!(s.Radius > 0) || !float.IsFinite(s.Radius) || !float.IsFinite(s.Center.X + s.Center.Y + s.Center.Z))
                throw new ArgumentException($"Setup 0x{setup.Id:X8} has a sphere with centre {s.Center} and radius {s.Radius}; radii must be positive and finite");
        return new BodyShape(spheres, setup.StepUpHeight, setup.StepDownHeight, setup.Height, setup.Radius) { SetupId = setup.Id };
    }

    public Sphere Foot => Spheres[0];
}
