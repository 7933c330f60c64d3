// Unreal build rules for an editor module linking libpoise (sketch, not built here).
using System.IO;
using UnrealBuildTool;

public class PoisePhysicsCleanup : ModuleRules {
  public PoisePhysicsCleanup(ReadOnlyTargetRules Target) : base(Target) {
    PCHUsage = PCHUsageMode.UseExplicitOrSharedPCHs;
    PublicDependencyModuleNames.AddRange(new[] { "Core", "CoreUObject", "Engine", "UnrealEd" });
    string poise = Path.Combine(ModuleDirectory, "..", "ThirdParty", "Poise");
    PublicIncludePaths.Add(Path.Combine(poise, "include"));  // poise.h only: a C ABI, no C++ types
    if (Target.Platform == UnrealTargetPlatform.Linux) {
      string lib = Path.Combine(poise, "lib", "libpoise.so.0");
      PublicAdditionalLibraries.Add(lib);
      RuntimeDependencies.Add(lib);
    } else if (Target.Platform == UnrealTargetPlatform.Win64) {
      PublicAdditionalLibraries.Add(Path.Combine(poise, "lib", "poise.lib"));
      PublicDelayLoadDLLs.Add("poise.dll");
      RuntimeDependencies.Add(Path.Combine(poise, "bin", "poise.dll"));
    }
  }
}
