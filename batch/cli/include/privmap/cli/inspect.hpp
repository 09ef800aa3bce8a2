#pragma once
// `privmap inspect …`: JSON lines describing a scene, poses and collisions.
//
// Every command builds its whole output before writing any of it, so bad input (which
// throws InputError) leaves nothing on stdout.

#include <filesystem>
#include <ostream>
#include <string>

namespace privmap::batch {

void inspectScene(const std::filesystem::path& scene, std::ostream& out);
void inspectFk(const std::filesystem::path& scene, const std::string& group,
               const std::filesystem::path& configs, std::ostream& out);
void inspectCollision(const std::filesystem::path& scene, const std::string& group,
                      const std::filesystem::path& configs, std::ostream& out);

}  // namespace privmap::batch
