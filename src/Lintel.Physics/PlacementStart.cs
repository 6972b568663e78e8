using System.Runtime.CompilerServices;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Physics;

/// <summary>Retail <c>AdjustPosition</c>: the cell a placement starts from, resolved from scratch.</summary>
internal static class PlacementStart
{
    /// <summary>
    /// An EnvCell containing the foot centre (the named one or one of its stab list), else the land cell under the
    /// point — or the interior of that land cell's building when it holds the point. Null when no cell does.
    /// </summary>
    [MethodImpl(SweepCompilation.Hot)]
    public static (ObjCell Cell, Position Position)? Find(CellGraph graph, BodyShape shape, Position p)
    {
        var id = p.Cell;
        var origin = p.Frame.Origin;
        var foot = p.Frame.LocalToGlobal(shape.Foot.Center);
        if (id.IsEnvCell)
        {
            if (graph.GetEnvCell(id) is not { } env) return null;
            if (env.PointInCell(foot)) return (env, p);
            foreach (var sid in env.StabList)
                if (graph.TryGetEnvCell(sid, out var other) && other.PointInCell(foot)) return (other, p with { Cell = sid });
            if (!env.SeenOutside) return null;
        }
        if (!LandDefs.AdjustToOutside(ref id, ref origin)) return null;
        var land = graph.GetLandCell(id);
        if (land == null) return null;
        // A building's interior may contain the point even when placed by an outdoor id.
        if (land.Building != null)
        {
            foreach (var portal in land.Building.Portals)
                if (graph.TryGetEnvCell(portal.OtherCell, out var inside) && inside.PointInCell(foot - LandDefs.GetBlockOffset(p.Cell, inside.Id)))
                    return (inside, new Position(inside.Id, new AFrame(origin + LandDefs.GetBlockOffset(inside.Id, id), p.Frame.Orientation)));
        }
        return (land, new Position(id, new AFrame(origin, p.Frame.Orientation)));
    }
}
