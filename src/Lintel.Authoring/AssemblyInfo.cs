namespace Lintel.Authoring;
