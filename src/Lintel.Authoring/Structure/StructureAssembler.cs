using System.Numerics;
using System.Security.Cryptography;
using Lintel.Dat;
using Lintel.Dat.IO;
using Lintel.Dat.Records;

namespace Lintel.Authoring;

/// <summary>
/// Turns a structure description into records: CellStructs (identical ones shared under one key), portal
/// visibility (stab lists, seen_outside, building-portal stab lists), EnvCells, and a building's shell and BuildInfo.
/// </summary>
internal sealed class StructureAssembler
{
    private readonly StructureBuilder _s;
    private readonly IReadOnlyList<Room> _rooms;

    public StructureAssembler(StructureBuilder s, IReadOnlyList<Room> rooms)
    {
        _s = s;
        _rooms = rooms;
    }

    public BuiltStructure Assemble()
    {
        if (_rooms.Count == 0) throw new InvalidOperationException($"structure '{_s.Name}' has no rooms");
        var environment = new EnvironmentRecord { Id = _s.EnvironmentId };
        var structKeys = CellStructs(environment);

        var solver = new PvsSolver(VisibilityGraph.From(_rooms), new PvsOptions(_s.Options.VisibilityBudget, _s.Options.VisibilityMaxDepth));
        var seen = _rooms.Select(r => solver.FromCell(r.Index)).ToList();
        var exits = _rooms.SelectMany(r => r.Portals.Where(p => p.IsExit).Select(p => (Room: r, Portal: p))).ToList();

        GfxObj? shell = null;
        BuildInfo? building = null;
        if (_s.Building is { } b)
        {
            shell = ShellFactory.Build(_rooms, exits, b, _s.Options);
            building = new BuildInfo
            {
                ModelId = shell.Id,
                Frame = _s.Frame,
                NumLeaves = (uint)DrawingBspBuilder.CountLeaves(shell.DrawingBsp!),
                Portals = [.. exits.Select(e => BuildingPortal(solver, e.Room, e.Portal))],
            };
        }

        var cells = _rooms.Select(r => EnvCell(r, environment.CellStructs[structKeys[r.Index]], seen[r.Index], exits)).ToList();
        var ids = _rooms.ToDictionary(r => r.Name, r => CellId(r.Index));
        return new BuiltStructure(_s.Name, _s.Landblock, _s.FirstCellPart, cells, environment, shell, building, ids);
    }

    private List<ushort> CellStructs(EnvironmentRecord environment)
    {
        var byContent = new Dictionary<string, ushort>();
        var keys = new List<ushort>(_rooms.Count);
        foreach (var room in _rooms)
        {
            var cs = CellStructFactory.Build(room, _s.Options);
            var w = new DatWriter();
            cs.Write(w);
            var hash = Convert.ToHexString(SHA256.HashData(w.WrittenSpan));
            if (!byContent.TryGetValue(hash, out var key))
            {
                key = (ushort)environment.CellStructs.Count;
                cs.Id = key;
                environment.CellStructs.Add(cs);
                byContent[hash] = key;
            }
            keys.Add(key);
        }
        return keys;
    }

    private ushort CellPart(int index) => (ushort)(_s.FirstCellPart + index);

    private uint CellId(int index) => CellDatIds.CellId((uint)_s.Landblock << 16, CellPart(index));

    // PortalSide (the client's meaning) is true iff the cell the portal leads to lies on the positive side of the
    // portal polygon's plane. LikeWall portals face their own cell, so the other side is behind them.
    private bool PortalSide => _s.Options.PortalWinding == PortalWinding.TowardNeighbour;

    private PortalFlags Flags => PortalFlags.ExactMatch | (PortalSide ? 0 : PortalFlags.PortalSideBit);

    private EnvCell EnvCell(Room room, CellStruct cs, PvsResult seen, List<(Room Room, RoomPortal Portal)> exits)
    {
        var portalIds = cs.PortalPolygonIds;
        var portals = room.Portals.Select((p, i) => new CellPortal
        {
            Flags = Flags,
            PolygonId = portalIds[i],
            OtherCellId = p.IsExit ? CellDatIds.OutsideCell : CellPart(p.OtherRoom),
            // An exit names its building portal (0xFFFF outside buildings): the reciprocal of BldPortal.OtherPortalId.
            OtherPortalId = p.IsExit ? (_s.Building is null ? ushort.MaxValue : (ushort)exits.FindIndex(e => e.Portal == p)) : (ushort)p.OtherPortal,
        }).ToArray();
        return new EnvCell
        {
            Id = CellId(room.Index),
            Flags = seen.SeesOutside ? EnvCellFlags.SeenOutside : EnvCellFlags.None,
            Surfaces = room.Surfaces.ToEnvCellSurfaces(),
            EnvironmentId = (ushort)_s.EnvironmentId,
            CellStructure = (ushort)cs.Id,
            Position = new Frame(_s.Frame.LocalToGlobal(room.LocalOrigin), _s.Frame.Orientation),
            Portals = portals,
            VisibleCells = [.. seen.Visible.Select(CellPart)],
            StaticObjects = [.. room.Statics.Select(st => new Stab(st.ModelId, new Frame(_s.Frame.LocalToGlobal(st.Position), Quaternion.Normalize(_s.Frame.Orientation * st.Orientation))))],
            HasStaticObjs = room.Statics.Count > 0,
        };
    }

    private BuildingPortal BuildingPortal(PvsSolver solver, Room room, RoomPortal exit)
    {
        var seen = solver.ThroughExit(room.Index, room.Portals.IndexOf(exit));
        return new BuildingPortal
        {
            Flags = Flags,
            OtherCellId = CellPart(room.Index),
            OtherPortalId = (ushort)room.Portals.IndexOf(exit),
            StabList = [.. seen.Visible.Select(CellPart)],
        };
    }
}
