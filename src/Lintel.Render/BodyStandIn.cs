using System.Numerics;

namespace Lintel.Render;

/// <summary>
/// What draws a body whose Setup has no drawable parts: an upright octagonal prism of unit radius and height on
/// its base (scaled to the body's cylinder when drawn), in one loud colour so it reads as a stand-in.
/// </summary>
internal static class BodyStandIn
{
    public static readonly Rgba Color = new(230, 60, 200);

    public static IMaterialSource Materials { get; } = new SolidMaterialSource();

    public static Mesh Mesh { get; } = Build();

    private static Mesh Build()
    {
        const int sides = 8;
        var positions = new List<Vector3>();
        var indices = new List<int>();
        var normals = new List<Vector3>();
        void Tri(Vector3 a, Vector3 b, Vector3 c)
        {
            int i = positions.Count;
            positions.Add(a);
            positions.Add(b);
            positions.Add(c);
            indices.Add(i);
            indices.Add(i + 1);
            indices.Add(i + 2);
            normals.Add(Vector3.Normalize(Vector3.Cross(b - a, c - a)));
        }
        for (int k = 0; k < sides; k++)
        {
            float a0 = k * MathF.Tau / sides, a1 = (k + 1) * MathF.Tau / sides;
            var p0 = new Vector3(MathF.Cos(a0), MathF.Sin(a0), 0);
            var p1 = new Vector3(MathF.Cos(a1), MathF.Sin(a1), 0);
            var up = Vector3.UnitZ;
            Tri(p0, p1, p1 + up); // side, facing out (counter-clockwise seen from outside)
            Tri(p0, p1 + up, p0 + up);
            Tri(up, p0 + up, p1 + up); // top
            Tri(Vector3.Zero, p1, p0); // bottom
        }
        var uvs = new Vector2[positions.Count];
        var colors = Enumerable.Repeat(Color, positions.Count).ToArray();
        return new Mesh([.. positions], uvs, colors, [.. indices], [.. normals], [new MeshPart(-1, 0, normals.Count, TwoSided: false)]);
    }
}
