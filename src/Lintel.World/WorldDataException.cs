namespace Lintel.World;

/// <summary>World data that parses but does not fit together (a cell naming a missing Environment, a portal to a missing cell, …).</summary>
public sealed class WorldDataException : Exception
{
    public WorldDataException(string message, Exception? inner = null)
        : base(message, inner)
    {
    }
}
