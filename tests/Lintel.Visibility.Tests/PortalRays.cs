using System.Numerics;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Visibility.Tests;

/// <summary>
/// Ground truth for visibility tests: a ray walked from cell to cell through the real portal polygons. In a
/// convex cell the ray leaves through exactly one bounding plane; if the exit point lies in one of the cell's
/// portal polygons on that plane the ray continues into the neighbour, otherwise a wall stops it.
/// </summary>
internal static class PortalRays
{
    /// <summary>The EnvCells a ray from <paramref name="eye"/> (landblock-local) reaches, starting in <paramref name="start"/>; <paramref name="outside"/> if it leaves through an exit.</summary>
    public static void Cast(CellGraph graph, EnvCell start, Vector3 eye, Vector3 dir, List<CellId> reached, out bool outside)
    {
        outside = false;
        var cell = start;
        var p = eye;
        for (int hop = 0; hop < 256; hop++)
        {
            if (!reached.Contains(cell.Id)) reached.Add(cell.Id);
            var local = cell.Frame.GlobalToLocal(p);
            var d = cell.Frame.GlobalToLocalVector(dir);
            // Exit distance: the smallest t at which the ray leaves a bounding half-space.
            float tExit = float.PositiveInfinity;
            Vector3 exitNormal = default;
            foreach (var node in cell.Structure.CellBsp.Nodes)
            {
                float denom = Vector3.Dot(node.Normal, d);
                if (denom >= -1e-7f) continue; // moving inward or parallel: never leaves through this plane
                float t = -(Vector3.Dot(node.Normal, local) + node.D) / denom;
                if (t < tExit)
                {
                    tExit = t;
                    exitNormal = node.Normal;
                }
            }
            if (float.IsInfinity(tExit)) return;
            var hit = local + d * tExit;
            EnvCell? next = null;
            bool found = false;
            for (int i = 0; i < cell.Portals.Count && !found; i++)
            {
                var portal = cell.Portals[i];
                var poly = cell.Structure.PortalPolygons[portal.PolygonIndex];
                if (MathF.Abs(poly.Plane.Distance(hit)) > 0.01f || !InsideStrict(poly, hit, 0.02f)) continue;
                found = true;
                if (portal.ExitsToOutside) outside = true;
                else next = graph.GetEnvCell(portal.OtherCell);
            }
            if (next == null) return;
            p = cell.Frame.LocalToGlobal(hit) + dir * 0.001f;
            cell = next;
        }
    }

    /// <summary>Inside the polygon by at least <paramref name="margin"/> (rays grazing a portal edge are ambiguous).</summary>
    private static bool InsideStrict(PortalPolygon poly, Vector3 p, float margin)
    {
        var n = poly.Plane.Normal;
        var v = poly.Vertices;
        for (int i = 0; i < v.Length; i++)
        {
            var edge = v[(i + 1) % v.Length] - v[i];
            var inward = Vector3.Normalize(Vector3.Cross(n, edge));
            if (Vector3.Dot(p - v[i], inward) < margin) return false;
        }
        return true;
    }

    /// <summary>A random direction inside the camera's view frustum (away from its edges).</summary>
    public static Vector3 RandomViewRay(Camera cam, Random rng)
    {
        float sx = (rng.NextSingle() * 2 - 1) * 0.98f, sy = (rng.NextSingle() * 2 - 1) * 0.98f;
        float t = cam.TanHalfFov;
        return Vector3.Normalize(cam.Forward + cam.Right * (sx * t * cam.Aspect) + cam.Up * (sy * t));
    }
}
