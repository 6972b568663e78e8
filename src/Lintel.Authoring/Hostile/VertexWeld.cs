using System.Numerics;

namespace Lintel.Authoring.Hostile;

/// <summary>
/// One position for each point a building's cells share. Each cell's faces are cut from its own planes, so the corner
/// two cells meet at comes out of each a few float ulps apart; the renderer places every cell's vertices in double and
/// closes a seam only between bit-identical points, and a pixel centre can fall in the sliver between two near-equal
/// edges (the hole oracle found one in 4,000 hostile poses). All the building's cells share its frame, so one canonical
/// local point per shared corner makes the meeting edges identical in every cell: the first point seen within the
/// tolerance is the one every later cell uses.
/// </summary>
internal sealed class VertexWeld(float tolerance)
{
    private readonly Dictionary<(int, int, int), List<Vector3>> _buckets = [];

    public Vector3[] All(IEnumerable<Vector3> points) => [.. points.Select(Canonical)];

    /// <summary>The point every cell uses for <paramref name="p"/> (a tolerance of 0 keeps every point as given).</summary>
    public Vector3 Canonical(Vector3 p)
    {
        if (tolerance <= 0) return p;
        var key = Key(p);
        for (int dx = -1; dx <= 1; dx++)
            for (int dy = -1; dy <= 1; dy++)
                for (int dz = -1; dz <= 1; dz++)
                    if (_buckets.TryGetValue((key.Item1 + dx, key.Item2 + dy, key.Item3 + dz), out var list))
                        foreach (var q in list)
                            if (Vector3.DistanceSquared(p, q) <= tolerance * tolerance) return q;
        if (!_buckets.TryGetValue(key, out var own)) _buckets[key] = own = [];
        own.Add(p);
        return p;
    }

    private (int, int, int) Key(Vector3 p) => ((int)MathF.Floor(p.X / tolerance), (int)MathF.Floor(p.Y / tolerance), (int)MathF.Floor(p.Z / tolerance));
}
