namespace Lintel.Dat.Tests; public class Smoke { [Xunit.Fact] public void Ok() { } }
