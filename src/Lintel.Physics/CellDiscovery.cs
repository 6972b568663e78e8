using System.Numerics;
using System.Runtime.CompilerServices;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Physics;

/// <summary>
/// Retail cell discovery: <c>CObjCell::find_cell_list</c> and the <c>find_transit_cells</c> /
/// <c>add_all_outside_cells</c> / <c>check_building_transit</c> it drives, over the shared <see cref="CellGraph"/>.
/// </summary>
internal sealed class CellDiscovery
{
    private readonly CellGraph _graph;

    public CellDiscovery(CellGraph graph) => _graph = graph;

    public CellGraph Graph => _graph;

    /// <summary>
    /// Retail <c>CObjCell::find_cell_list</c>: (1) seed — an EnvCell seeds itself, a land position its outdoor
    /// neighbourhood; (2) expand through portals, transitively; (3) when <paramref name="pick"/>, choose the one
    /// cell containing sphere 0's centre — an interior cell wins and ends the search; (4) for an interior
    /// position, prune every candidate that is neither the current cell nor in its stab list. Retail breaks out
    /// of the pick and still prunes (ACE returns early and skips the prune).
    /// </summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public ObjCell? FindCellList(CellArray array, Position pos, int numSphere, ReadOnlySpan<Sphere> spheres, SpherePath? path, bool pick)
    {
        if (array.IsBuiltFor(pos, numSphere, spheres, pick))
        {
            // Built for exactly these inputs already (CellArray.IsBuiltFor): the same cells, pick and flag.
            var built = pick ? array.BuiltContaining : null;
            if (path != null && (array.BuiltHitsInterior || built is EnvCell)) path.HitsInteriorCell = true;
            return built;
        }
        bool hitsInteriorBefore = path is { HitsInteriorCell: true };
        if (path != null) path.HitsInteriorCell = false; // to learn what this build sets; restored below
        array.Clear();
        var id = pos.Cell;
        ObjCell? visible = _graph.GetVisible(id);

        if (id.IsEnvCell)
        {
            if (path != null) path.HitsInteriorCell = true;
            if (visible != null) array.Add(visible);
        }
        else AddAllOutsideCells(array, pos, numSphere, spheres);

        ObjCell? containing = null;
        bool discoveryHitsInterior = path is { HitsInteriorCell: true };
        if (visible != null && numSphere > 0)
        {
            for (int i = 0; i < array.Count; i++) // the count grows as transit cells are added: a transitive closure
                FindTransitCells(i, array, pos, numSphere, spheres, path);

            discoveryHitsInterior = path is { HitsInteriorCell: true };
            if (pick)
            {
                for (int i = 0; i < array.Count; i++)
                {
                    var cell = array[i];
                    // ObjCell.PointInCell; an EnvCell's centre in its frame is the one its portal test computed.
                    bool inside = cell is EnvCell env
                        ? env.Structure.CellBsp.PointInCell(LocalCenter(array, i, env, 0, pos, spheres))
                        : cell.PointInCell(spheres[0].Center - LandDefs.GetBlockOffset(pos.Cell, cell.Id));
                    if (!inside) continue;
                    containing = cell;
                    if (cell.Id.IsEnvCell)
                    {
                        if (path != null) path.HitsInteriorCell = true;
                        break; // interior wins
                    }
                }
            }
        }

        if (array.DoNotLoadCells && id.IsEnvCell && visible != null)
        {
            for (int i = array.Count - 1; i >= 0; i--)
            {
                var cid = array[i].Id;
                if (cid != visible.Id && !visible.StabListContains(cid)) array.RemoveAt(i);
            }
        }
        array.RememberBuild(pos, numSphere, spheres, pick, containing, discoveryHitsInterior);
        if (path != null && hitsInteriorBefore) path.HitsInteriorCell = true;
        return containing;
    }

    private void FindTransitCells(int index, CellArray array, Position pos, int numSphere, ReadOnlySpan<Sphere> spheres, SpherePath? path)
    {
        var cell = array[index];
        if (cell is EnvCell env) FindEnvTransitCells(env, index, array, pos, numSphere, spheres);
        else if (cell is LandCell land)
        {
            // Retail CLandCell::find_transit_cells: the neighbourhood again, then the building on this cell.
            AddAllOutsideCells(array, pos, numSphere, spheres);
            if (land.Building is { } building) FindBuildingTransitCells(land, building, array, pos, numSphere, spheres, path);
        }
    }

    /// <summary>Sphere <paramref name="s"/>'s centre in the frame of EnvCell <paramref name="index"/> of the array (computed once per build).</summary>
    private static Vector3 LocalCenter(CellArray array, int index, EnvCell cell, int s, Position pos, ReadOnlySpan<Sphere> spheres)
    {
        if (array.TryGetLocalCenter(index, s, out var local)) return local;
        local = cell.Frame.GlobalToLocal(spheres[s].Center - LandDefs.GetBlockOffset(pos.Cell, cell.Id));
        array.SetLocalCenter(index, s, local);
        return local;
    }

    /// <summary>
    /// Retail <c>CEnvCell::find_transit_cells</c> (sphere variant). A neighbour already in the array is not tested
    /// again (adding it again would change nothing); a neighbour is reached through the portal's own link
    /// (retail <c>other_cell_ptr</c>, <see cref="EnvCell.PortalCell"/>), the graph only for one its landblock lacks.
    /// </summary>
    [MethodImpl(SweepCompilation.Hot)]
    private void FindEnvTransitCells(EnvCell cell, int index, CellArray array, Position pos, int numSphere, ReadOnlySpan<Sphere> spheres)
    {
        bool checkOutside = false;
        var portals = cell.PortalArray;
        for (int p = 0; p < portals.Length; p++)
        {
            var portal = portals[p];
            if (portal.ExitsToOutside)
            {
                // The exit's plane is infinite here: near it, the outdoor cells become candidates.
                var plane = cell.Structure.PortalPolygonArray[portal.PolygonIndex].Plane;
                for (int s = 0; s < numSphere && !checkOutside; s++)
                {
                    float d = plane.Distance(LocalCenter(array, index, cell, s, pos, spheres));
                    float rad = spheres[s].Radius + Geometry.Epsilon;
                    if (d > -rad && d < rad) checkOutside = true;
                }
                continue;
            }
            var other = cell.PortalCell(p);
            if (other == null && !_graph.TryGetEnvCell(portal.OtherCell, out other))
            {
                // A neighbour the world lacks or could not build is an error only when a sphere reaches its doorway.
                var polygon = cell.Structure.PortalPolygonArray[portal.PolygonIndex];
                for (int s = 0; s < numSphere; s++)
                    if (polygon.SphereTouches(LocalCenter(array, index, cell, s, pos, spheres), spheres[s].Radius + Geometry.Epsilon))
                        throw _graph.PortalError(cell.Id, p, portal.OtherCell);
                continue;
            }
            if (array.Contains(other.Id)) continue;
            var toOther = LandDefs.GetBlockOffset(pos.Cell, other.Id);
            var bsp = other.Structure.CellBsp;
            for (int s = 0; s < numSphere; s++)
            {
                // EnvCell.SphereIntersectsCell, with the centre kept for the new entry.
                var local = other.Frame.GlobalToLocal(spheres[s].Center - toOther);
                if (bsp.SphereIntersectsCell(local, spheres[s].Radius) != BoundingType.Outside)
                {
                    array.SetLocalCenter(array.Add(other), s, local);
                    break;
                }
            }
        }
        if (checkOutside) AddAllOutsideCells(array, pos, numSphere, spheres);
    }

    /// <summary>Retail <c>CBuildingObj::find_building_transit_cells</c> → <c>CEnvCell::check_building_transit</c>.</summary>
    private void FindBuildingTransitCells(LandCell land, Building building, CellArray array, Position pos, int numSphere, ReadOnlySpan<Sphere> spheres, SpherePath? path)
    {
        for (int i = 0; i < building.Portals.Count; i++)
        {
            var portal = building.Portals[i];
            if (portal.OtherPortalIndex == 0xFFFF) continue;
            if (!_graph.TryGetEnvCell(portal.OtherCell, out var interior)) continue;
            var toInterior = LandDefs.GetBlockOffset(pos.Cell, interior.Id);
            for (int s = 0; s < numSphere; s++)
            {
                // EnvCell.SphereIntersectsCell, with the centre kept for the entry.
                var local = interior.Frame.GlobalToLocal(spheres[s].Center - toInterior);
                if (interior.Structure.CellBsp.SphereIntersectsCell(local, spheres[s].Radius) == BoundingType.Outside) continue;
                if (path != null) path.HitsInteriorCell = true;
                array.SetLocalCenter(array.Add(interior), s, local);
                break;
            }
        }
    }

    /// <summary>
    /// Retail <c>CLandCell::add_all_outside_cells</c> (sphere variant): the land cell under each sphere centre and
    /// the neighbours whose edge lies within the sphere's radius.
    /// </summary>
    [MethodImpl(SweepCompilation.Hot)]
    public void AddAllOutsideCells(CellArray array, Position pos, int numSphere, ReadOnlySpan<Sphere> spheres)
    {
        if (array.AddedOutside) return;
        if (numSphere == 0)
        {
            var id0 = pos.Cell;
            var o0 = pos.Frame.Origin;
            if (LandDefs.AdjustToOutside(ref id0, ref o0)) AddOutsideCell(array, id0.GlobalCellX, id0.GlobalCellY);
            array.AddedOutside = true;
            return;
        }
        for (int s = 0; s < numSphere; s++)
        {
            var id = pos.Cell;
            var center = spheres[s].Center;
            if (!LandDefs.AdjustToOutside(ref id, ref center)) break;
            float px = center.X - MathF.Floor(center.X / LandDefs.CellLength) * LandDefs.CellLength;
            float py = center.Y - MathF.Floor(center.Y / LandDefs.CellLength) * LandDefs.CellLength;
            float minRad = spheres[s].Radius, maxRad = LandDefs.CellLength - minRad;
            int gx = id.GlobalCellX, gy = id.GlobalCellY;
            AddOutsideCell(array, gx, gy);
            if (px > maxRad)
            {
                AddOutsideCell(array, gx + 1, gy);
                if (py > maxRad) AddOutsideCell(array, gx + 1, gy + 1);
                if (py < minRad) AddOutsideCell(array, gx + 1, gy - 1);
            }
            if (px < minRad)
            {
                AddOutsideCell(array, gx - 1, gy);
                if (py > maxRad) AddOutsideCell(array, gx - 1, gy + 1);
                if (py < minRad) AddOutsideCell(array, gx - 1, gy - 1);
            }
            if (py > maxRad) AddOutsideCell(array, gx, gy + 1);
            if (py < minRad) AddOutsideCell(array, gx, gy - 1);
        }
        array.AddedOutside = true;
    }

    [MethodImpl(SweepCompilation.HotInline)]
    private void AddOutsideCell(CellArray array, int gx, int gy)
    {
        if (!CellId.TryFromGlobalCell(gx, gy, out var id)) return;
        // The head's sphere is nearly always over the foot's cells: retail's add_cell would ignore the duplicate, so
        // the graph need not be asked for it (a concurrent look-up per cell, for every sphere of every build).
        if (array.AddExisting(id)) return;
        if (_graph.GetLandCell(id) is { } cell) array.AddNew(cell);
    }
}
