using System.Numerics;
using Lintel.Dat;
using Lintel.Dat.Records;

namespace Lintel.Authoring.Synthetic;

/// <summary>
/// A structure built once by <see cref="StructureBuilder"/> (its Environment, cells, stab lists, shell) and stamped
/// into many landblocks: each copy renumbers the cells from a first cell part and carries them by a placement frame,
/// as retail reuses one Environment for every building of a kind.
/// </summary>
internal sealed class StructureTemplate
{
    private readonly BuiltStructure _built;

    public StructureTemplate(BuiltStructure built, float footprintRadius)
    {
        _built = built;
        FootprintRadius = footprintRadius;
    }

    public int CellCount => _built.Cells.Count;

    public bool IsBuilding => _built.Building != null;

    /// <summary>Radius (metres, about the structure origin) that holds the structure's ground footprint.</summary>
    public float FootprintRadius { get; }

    public EnvironmentRecord Environment => _built.Environment;

    public GfxObj? Shell => _built.Shell;

    /// <summary>The template's cells renumbered from <paramref name="firstPart"/> of <paramref name="landblock"/> and placed by <paramref name="placement"/>.</summary>
    public IEnumerable<EnvCell> Cells(ushort landblock, ushort firstPart, Frame placement)
    {
        int shift = firstPart - _built.FirstCellPart;
        foreach (var t in _built.Cells)
        {
            var cell = new EnvCell
            {
                Id = (uint)landblock << 16 | (ushort)((t.Id & 0xFFFF) + shift),
                Flags = t.Flags,
                Surfaces = t.Surfaces,
                EnvironmentId = t.EnvironmentId,
                CellStructure = t.CellStructure,
                Position = Place(placement, t.Position),
                Portals = [.. t.Portals.Select(p => new CellPortal
                {
                    Flags = p.Flags,
                    PolygonId = p.PolygonId,
                    OtherCellId = p.OtherCellId == 0xFFFF ? p.OtherCellId : (ushort)(p.OtherCellId + shift),
                    OtherPortalId = p.OtherPortalId,
                })],
                VisibleCells = [.. t.VisibleCells.Select(v => (ushort)(v + shift))],
                StaticObjects = [.. t.StaticObjects.Select(s => new Stab(s.Id, Place(placement, s.Frame)))],
                RestrictionObj = t.RestrictionObj,
            };
            yield return cell;
        }
    }

    /// <summary>The building's LandBlockInfo entry for a copy (null for a dungeon).</summary>
    public BuildInfo? Building(ushort firstPart, Frame placement)
    {
        if (_built.Building is not { } b) return null;
        int shift = firstPart - _built.FirstCellPart;
        return new BuildInfo
        {
            ModelId = b.ModelId,
            Frame = Place(placement, b.Frame),
            NumLeaves = b.NumLeaves,
            Portals = [.. b.Portals.Select(p => new BuildingPortal
            {
                Flags = p.Flags,
                OtherCellId = (ushort)(p.OtherCellId + shift),
                OtherPortalId = p.OtherPortalId,
                StabList = [.. p.StabList.Select(s => (ushort)(s + shift))],
            })],
        };
    }

    /// <summary><paramref name="local"/> (in the template's landblock frame) carried by <paramref name="placement"/>.</summary>
    private static Frame Place(Frame placement, Frame local) =>
        new(placement.Origin + Vector3.Transform(local.Origin, placement.Orientation), Quaternion.Normalize(placement.Orientation * local.Orientation));
}
