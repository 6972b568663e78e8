using Lintel.Dat.Records;

namespace Lintel.Dat.Container;

/// <summary>One thing wrong with a dat: which entry (if any), where in the file, and what.</summary>
public sealed record DatProblem(uint? Id, long? FileOffset, string Message)
{
    public override string ToString() =>
        $"{(Id is uint id ? $"0x{id:X8}" : "(directory)")} @ {(FileOffset is long o ? $"0x{o:X}" : "?")}: {Message}";
}

/// <summary>The result of verifying a dat.</summary>
public sealed record DatVerifyReport(string File, int Entries, int TypedRecords, int RawRecords, IReadOnlyList<DatProblem> Problems)
{
    /// <summary>
    /// Records that read fine but do not fit together (a landblock's EnvCells against its LandBlockInfo's count): the
    /// loader copes (the absent cell is missing, the extra one unreachable), so they do not make the file unclean.
    /// </summary>
    public IReadOnlyList<DatProblem> Warnings { get; init; } = [];

    public bool IsClean => Problems.Count == 0;
}

/// <summary>
/// Checks a whole dat: the header, every directory node (counts, order, key ranges, loops), every block chain
/// (inside the file, no loops, no block used twice, next = 0 on the last block) and parses every record
/// Lintel has a type for. In a cell dat it also checks each landblock's EnvCells against its LandBlockInfo's
/// count (the format stores only the count: a loader looks for 0x0100 … 0x0100 + NumCells − 1) and reports each
/// mismatch as a warning. Problems are collected, not thrown, so one run reports them all.
/// </summary>
public static class DatVerifier
{
    /// <summary>Stop collecting after this many problems (a badly broken file would otherwise list millions).</summary>
    public const int MaxProblems = 1000;

    public static DatVerifyReport Verify(DatFile dat, IProgress<(int Done, int Total)>? progress = null, CancellationToken cancel = default)
    {
        using var map = dat.Map(); // the spans read below stay mapped however another thread disposes the file
        var problems = new List<DatProblem>();
        void Add(uint? id, long? offset, string message)
        {
            if (problems.Count < MaxProblems) problems.Add(new DatProblem(id, offset, message));
        }

        var h = dat.Header;
        if (h.FileSize != dat.Length)
            Add(null, 0x148, $"header file size {h.FileSize} differs from the real length {dat.Length}");

        int bs = h.BlockSize;
        long blockCount = (dat.Length + bs - 1) / bs;
        var owner = new int[blockCount]; // 0 = free, otherwise 1 + index of the chain that uses the block
        // Every entry and directory node has a chain of at least one block: the block count bounds both lists, so they
        // are made once at that bound rather than grown and copied (at most a million, 32 MB; past that they grow).
        // Close to their size in a cell dat (a block or two per entry); more than needed where entries span many blocks.
        int expected = (int)Math.Min(blockCount, 1 << 20);
        // Each chain is named (for a message) only when a problem names it: an entry's id or a directory node's offset.
        var chains = new List<(bool Node, uint Key)>(expected);
        static string ChainName((bool Node, uint Key) c) => c.Node ? $"directory node 0x{c.Key:X}" : $"entry 0x{c.Key:X8}";
        var entries = new List<DatEntry>(expected);

        void WalkChain(uint offset, long size, uint? id)
        {
            int chain = chains.Count + 1;
            var self = id is uint entryId ? (false, entryId) : (true, offset);
            chains.Add(self);
            long pos = offset, left = size;
            int per = bs - 4;
            while (true)
            {
                if (pos < DatHeader.ByteSize || pos + 4 > dat.Length)
                {
                    Add(id, pos, $"{ChainName(self)}: block offset 0x{pos:X} is outside the file");
                    return;
                }
                long block = pos / bs;
                if (pos % bs != h.FirstBlockOffset % bs)
                    Add(id, pos, $"{ChainName(self)}: block offset 0x{pos:X} is not on a block boundary");
                if (owner[block] == chain)
                {
                    Add(id, pos, $"{ChainName(self)}: chain loops back to block 0x{pos:X}");
                    return;
                }
                if (owner[block] != 0)
                    Add(id, pos, $"{ChainName(self)}: block 0x{pos:X} is also used by {ChainName(chains[owner[block] - 1])}");
                owner[block] = chain;
                uint next = dat.UInt32Leased(pos); // inside the file: checked above
                long take = Math.Min(per, left);
                if (pos + 4 + take > dat.Length)
                {
                    Add(id, pos, $"{ChainName(self)}: block data runs past the end of the file");
                    return;
                }
                left -= take;
                if (left <= 0)
                {
                    if (next != 0) Add(id, pos, $"{ChainName(self)}: last block has next = 0x{next:X}, expected 0");
                    return;
                }
                if (next == 0)
                {
                    Add(id, pos, $"{ChainName(self)}: chain ends with {left} of {size} bytes unread");
                    return;
                }
                pos = next;
            }
        }

        // Directory: depth-first with key bounds, so misplaced ids and loops are found.
        // Every damaged node is named with its offset; the walk goes on past it, so the entries still reachable are
        // checked too (what a lookup still finds).
        var visited = new HashSet<uint>();
        var stack = new Stack<(uint Offset, ulong Min, ulong Max, int Depth, uint Parent)>();
        if (h.RootOffset != 0) stack.Push((h.RootOffset, 0, uint.MaxValue, 0, 0));
        while (stack.Count > 0 && problems.Count < MaxProblems)
        {
            cancel.ThrowIfCancellationRequested();
            var (offset, min, max, depth, parent) = stack.Pop();
            if (!visited.Add(offset))
            {
                Add(null, offset, $"directory node 0x{offset:X} is reached twice, from node 0x{parent:X} (the B-tree loops)");
                continue;
            }
            if (depth >= DatFile.MaxTreeDepth)
            {
                Add(null, offset, $"directory node 0x{offset:X}: deeper than {DatFile.MaxTreeDepth} levels");
                continue;
            }
            WalkChain(offset, DirectoryNode.ByteSize, null);
            DirectoryNode node;
            try
            {
                node = dat.GetNode(offset, keep: false);
            }
            catch (DatFormatException ex)
            {
                Add(ex.RecordId, ex.FileOffset ?? offset, $"directory node 0x{offset:X}{(parent != 0 ? $" (child of node 0x{parent:X})" : "")} cannot be read: {ex.Expected}");
                continue;
            }
            if (node.Damage != null) Add(null, offset, $"directory node 0x{offset:X}: {node.Damage}");
            for (int i = 0; i < node.Ids.Length; i++)
            {
                if (node.Ids[i] < min || node.Ids[i] > max)
                    Add(node.Ids[i], offset, $"directory node 0x{offset:X}: id is outside its subtree's range 0x{min:X8}..0x{max:X8}");
                entries.Add(node.Entries[i]);
            }
            for (int c = node.Children.Length - 1; c >= 0; c--)
            {
                if (node.Children[c] == 0) continue; // dangling: reported with the node's damage
                // An unsorted node gives its children no key range to check against.
                ulong lo = !node.IsSorted ? min : c == 0 ? min : node.Ids[c - 1] + 1UL;
                ulong hi = !node.IsSorted ? max : c == node.Ids.Length ? max : node.Ids[c] - 1UL;
                stack.Push((node.Children[c], lo, hi, depth + 1, offset));
            }
        }

        entries.Sort((a, b) => a.Id.CompareTo(b.Id));
        var cellCounts = new Dictionary<ushort, (uint Count, DatEntry Info)>(); // landblock → its LandBlockInfo's NumCells
        int typed = 0, raw = 0;
        for (int i = 0; i < entries.Count && problems.Count < MaxProblems; i++)
        {
            cancel.ThrowIfCancellationRequested();
            var e = entries[i];
            if (i > 0 && entries[i - 1].Id == e.Id) Add(e.Id, e.Offset, "id appears twice in the directory");
            if (e.Size > dat.Length)
            {
                Add(e.Id, e.Offset, $"entry size {e.Size} is larger than the file");
                continue;
            }
            WalkChain(e.Offset, e.Size, e.Id);
            var type = DatRecordTypes.Classify(dat.Kind, e.Id);
            if (!DatRecordTypes.IsTyped(type))
            {
                raw++;
                continue;
            }
            try
            {
                var record = DatRecordTypes.Read(dat, e); // the entry as the walk found it: a damaged tree may not find it by lookup
                if (record is LandBlockInfo info) cellCounts[(ushort)(e.Id >> 16)] = (info.NumCells, e);
                typed++;
            }
            catch (DatFormatException ex)
            {
                Add(e.Id, ex.FileOffset ?? e.Offset, $"{type}: {ex.Expected}");
            }
            if ((i & 255) == 0) progress?.Report((i, entries.Count));
        }
        var warnings = new List<DatProblem>();
        if (dat.Kind == DatKind.Cell)
            CheckCellCounts(entries, cellCounts, (id, offset, message) =>
            {
                if (warnings.Count < MaxProblems) warnings.Add(new DatProblem(id, offset, message));
            });
        progress?.Report((entries.Count, entries.Count));
        if (problems.Count >= MaxProblems)
            problems.Add(new DatProblem(null, null, $"stopped after {MaxProblems} problems"));
        return new DatVerifyReport(dat.Path, entries.Count, typed, raw, problems) { Warnings = warnings };
    }

    /// <summary>
    /// Per landblock (the sorted entries hold its EnvCells together): the EnvCells present must be exactly
    /// 0x0100 … 0x0100 + NumCells − 1 of its LandBlockInfo. One problem per kind and landblock, naming the first id.
    /// </summary>
    private static void CheckCellCounts(List<DatEntry> sorted, Dictionary<ushort, (uint Count, DatEntry Info)> counts, Action<uint?, long?, string> add)
    {
        int i = 0;
        while (i < sorted.Count)
        {
            ushort block = (ushort)(sorted[i].Id >> 16);
            uint expect = counts.TryGetValue(block, out var c) ? c.Count : 0;
            uint next = CellDatIds.FirstEnvCellPart; // the next part the count calls for
            uint missing = 0, extra = 0;
            uint? firstMissing = null, firstExtra = null;
            DatEntry? extraEntry = null;
            for (; i < sorted.Count && sorted[i].Id >> 16 == block; i++)
            {
                uint part = sorted[i].Id & 0xFFFF;
                if (part < CellDatIds.FirstEnvCellPart || part > CellDatIds.LastEnvCellPart) continue;
                if (part - CellDatIds.FirstEnvCellPart >= expect)
                {
                    if (extra++ == 0) (firstExtra, extraEntry) = (sorted[i].Id, sorted[i]);
                    continue;
                }
                if (part > next)
                {
                    firstMissing ??= (uint)block << 16 | next;
                    missing += part - next;
                }
                next = part + 1;
            }
            uint end = CellDatIds.FirstEnvCellPart + expect;
            if (next < end)
            {
                firstMissing ??= (uint)block << 16 | next;
                missing += end - next;
            }
            if (missing > 0)
                add(c.Info.Id, c.Info.Offset, $"landblock info lists {expect} EnvCells but 0x{firstMissing:X8}{(missing > 1 ? $" and {missing - 1} more" : "")} {(missing > 1 ? "are" : "is")} not in the dat");
            if (extra > 0)
                add(firstExtra, extraEntry!.Value.Offset, counts.ContainsKey(block)
                    ? $"EnvCell is beyond the {expect} its landblock info 0x{(uint)block << 16 | CellDatIds.LandBlockInfoCellPart:X8} lists{(extra > 1 ? $" (with {extra - 1} more)" : "")}: no loader will find it"
                    : $"EnvCell{(extra > 1 ? $" and {extra - 1} more" : "")} in a landblock with no landblock info 0x{(uint)block << 16 | CellDatIds.LandBlockInfoCellPart:X8}: no loader will find {(extra > 1 ? "them" : "it")}");
        }
    }
}
