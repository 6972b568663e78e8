using System.Numerics;
using Lintel.World.Caching;
using Lintel.World.Cells;

namespace Lintel.World.Sources;

/// <summary>A landblock's outdoor objects and their colliders in its own frame (built once, shared with its neighbours).</summary>
/// <param name="Objects">The objects that could be built (the others are in <paramref name="Faults"/>).</param>
internal sealed record OutdoorColliders(StaticObject[] Objects, StaticPart[] Parts, StaticShape[] Shapes, LandblockFault[] Faults);

/// <summary>
/// The bookkeeping of one landblock load: the shared geometry it holds or only consulted (for the graph's budget)
/// and what it had to leave out.
/// </summary>
internal sealed class LandblockLoad(CellId blockId)
{
    public HashSet<Resident> Held { get; } = [];

    public List<Resident> Consulted { get; } = [];

    public List<LandblockFault> Faults { get; } = [];

    public CellId Block => blockId;

    public void Fault(LandblockFaultKind kind, CellId cell, string message) => Faults.Add(new LandblockFault(kind, cell, message));

    /// <summary>
    /// Places static objects' colliders in their owner's landblock frame (retail <c>CPhysicsObj::FindObjCollisions</c>'s
    /// choice, made per model by <see cref="PortalGeometry.Colliders"/>): parts at the object's frame combined with
    /// their resting placement, shapes at the object's frame, both at the object's scale.
    /// An object whose frame or model is unusable is left out with a <see cref="LandblockFaultKind.DroppedObject"/>
    /// fault on <paramref name="cell"/>; the usable ones go to <paramref name="usable"/>.
    /// </summary>
    public void Place(PortalGeometry geometry, string owner, CellId cell, StaticObject[] statics, List<StaticObject> usable, List<StaticPart> parts, List<StaticShape> shapes)
    {
        for (int i = 0; i < statics.Length; i++)
        {
            var o = statics[i];
            var f = o.Frame;
            string what = o.IsScenery ? $"{owner} scenery: object {i} (0x{o.ModelId:X8})" : $"{owner}: static object {i} (0x{o.ModelId:X8})";
            if (!SetupRest.IsUsable(f))
            {
                Fault(LandblockFaultKind.DroppedObject, cell, $"{what} has a non-finite or zero-length frame {f.Origin} {f.Orientation}; it is left out");
                continue;
            }
            if (!(o.Scale > 0) || !float.IsFinite(o.Scale))
            {
                Fault(LandblockFaultKind.DroppedObject, cell, $"{what} has scale {o.Scale}; it must be positive and finite; it is left out");
                continue;
            }
            var entry = geometry.Colliders(statics[i].ModelId);
            if (entry.Fault is { } fault)
            {
                Fault(LandblockFaultKind.DroppedObject, cell, $"{what} is left out: {fault.Message}");
                continue;
            }
            Held.Add(entry);
            usable.Add(statics[i]);
            f = f with { Orientation = Quaternion.Normalize(f.Orientation) };
            var model = entry.Value!;
            // A dat's static objects carry no scale (1); generated scenery draws its own, which scales parts and their offsets.
            foreach (var t in model.Parts)
                parts.Add(new StaticPart(t.GfxObjId, t.Bsp, f.Combine(t.Frame with { Origin = t.Frame.Origin * o.Scale }), t.Scale * o.Scale, o.IsScenery));
            foreach (var t in model.Shapes)
                shapes.Add(t with { Frame = f, Scale = o.Scale, IsScenery = o.IsScenery });
        }
    }
}
