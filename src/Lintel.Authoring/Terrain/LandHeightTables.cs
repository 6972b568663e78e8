namespace Lintel.Authoring;

/// <summary>Land height tables (Region.LandDefs.LandHeightTable: the metres each LandBlock height byte stands for).</summary>
public static class LandHeightTables
{
    /// <summary>
    /// A retail-like table: strictly increasing and non-linear, fine steps low down (0.8 m) and coarse ones on the
    /// peaks (≈2.3 m): h(i) = 0.8·i + 0.003·i², from 0 to ≈399 m.
    /// </summary>
    public static float[] RetailLike()
    {
        var table = new float[Lintel.Dat.Records.LandDefs.HeightTableLength];
        for (int i = 0; i < table.Length; i++) table[i] = 0.8f * i + 0.003f * i * i;
        return table;
    }

    /// <summary>The index whose height is nearest (ties to the lower index); heights outside the table clamp.</summary>
    public static byte NearestIndex(IReadOnlyList<float> table, float height)
    {
        if (table.Count != Lintel.Dat.Records.LandDefs.HeightTableLength)
            throw new ArgumentException($"a land height table has {Lintel.Dat.Records.LandDefs.HeightTableLength} entries, not {table.Count}");
        int lo = 0, hi = table.Count - 1;
        while (lo < hi)
        {
            int mid = (lo + hi) / 2;
            if (table[mid] < height) lo = mid + 1;
            else hi = mid;
        }
        if (lo > 0 && height - table[lo - 1] <= table[lo] - height) lo--;
        return (byte)lo;
    }
}
