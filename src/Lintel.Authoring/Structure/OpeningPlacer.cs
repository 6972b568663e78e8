namespace Lintel.Authoring;

/// <summary>Finds where an opening goes: the face two rooms share, and the opening's rectangle on it.</summary>
internal static class OpeningPlacer
{
    /// <summary>How close two faces must be to count as shared, and the slack for "inside" checks (metres).</summary>
    public const float Tolerance = 1e-3f;

    /// <summary>The face of <paramref name="a"/> that touches <paramref name="b"/>, and the opening's rectangle on it.</summary>
    public static (Face Face, Rect2 Rect) Between(Room a, Room b, Opening opening)
    {
        foreach (var face in Faces.All)
        {
            if (MathF.Abs(a.PlaneOf(face) - b.PlaneOf(face.Opposite())) > Tolerance) continue;
            var shared = face.RectOf(a.Box).Intersect(face.Opposite().RectOf(b.Box));
            if (!shared.IsValid(Tolerance)) continue;
            if (!a.AllowsOpening(face) || !b.AllowsOpening(face.Opposite()))
                throw new ArgumentException($"rooms '{a.Name}' and '{b.Name}' meet on a face that cannot hold an opening (stairs and ramps open only at their two ends and their ceiling)");
            float floor = MathF.Max(a.FloorAt(face), b.FloorAt(face.Opposite()));
            var rect = Place(opening, face, shared, floor, $"'{a.Name}'–'{b.Name}'");
            return (face, rect);
        }
        throw new ArgumentException($"rooms '{a.Name}' {a.Box} and '{b.Name}' {b.Box} do not share a face");
    }

    /// <summary>The opening's rectangle on one of a room's faces, to the outside.</summary>
    public static Rect2 Exit(Room room, Face face, Opening opening)
    {
        if (!room.AllowsOpening(face))
            throw new ArgumentException($"'{room.Name}' is a slope: it opens only at its two ends and its ceiling, not at {face}");
        return Place(opening, face, face.RectOf(room.Box), room.FloorAt(face), $"'{room.Name}' {face} exit");
    }

    private static Rect2 Place(Opening o, Face face, Rect2 shared, float floor, string where)
    {
        Rect2 rect;
        switch (o.Kind)
        {
            case OpeningKind.Full:
                return shared;
            case OpeningKind.Hatch:
                if (face.IsWall()) throw new ArgumentException($"{where}: a hatch goes in a floor or ceiling, not a wall");
                var c = shared.Center;
                rect = new Rect2(c.X + o.Offset - o.Width / 2, c.Y + o.OffsetV - o.Height / 2, c.X + o.Offset + o.Width / 2, c.Y + o.OffsetV + o.Height / 2);
                break;
            default:
                if (!face.IsWall()) throw new ArgumentException($"{where}: a {o.Kind} goes in a wall; use a hatch for floors and ceilings");
                float u = shared.Center.X + o.Offset, v0 = floor + o.Sill;
                rect = new Rect2(u - o.Width / 2, v0, u + o.Width / 2, v0 + o.Height);
                break;
        }
        if (!rect.IsValid(Tolerance)) throw new ArgumentException($"{where}: the opening needs a positive width and height");
        if (!shared.Contains(rect, Tolerance))
            throw new ArgumentException($"{where}: the opening {rect} does not fit the shared face {shared}");
        return rect.Intersect(shared); // snap what the tolerance let through onto the face

    }
}
