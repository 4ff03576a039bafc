// The pieces loadViewScene assembles a ViewScene from, one file each: materials, textures and cameras
// (gltf_view_materials.cpp) and primitives (gltf_view_primitives.cpp). Messages from the first three name
// the JSON path; the loader adds the file.
#pragma once

#include "gltf/gltf_document.hpp"
#include "texgraph/view_scene.hpp"

#include <string>
#include <vector>

namespace texgraph {

std::vector<ViewTexture> viewTextures(const tinygltf::Model& model);
std::vector<ViewMaterial> viewMaterials(const tinygltf::Model& model);
// The cameras of the scene's nodes, with their world matrices; messages name `source`.
std::vector<ViewCamera> viewCameras(const tinygltf::Model& model, const std::string& source);
// The KHR_lights_punctual lights of the scene's nodes (world placement comes from the pose).
std::vector<ViewLight> viewLights(const tinygltf::Model& model, const std::string& source);

// Every node of the file with its rest transform and parent (the hierarchy checked by visitSceneNodes
// first), and an order that puts parents first; skins and animations, every index and accessor checked.
// Messages name `source` and the JSON path.
std::vector<ViewNode> viewNodes(const tinygltf::Model& model, std::vector<int>& order);
std::vector<ViewSkin> viewSkins(const tinygltf::Model& model, const std::string& source);
std::vector<ViewAnimation> viewAnimations(const tinygltf::Model& model, const std::string& source,
                                          std::vector<std::string>& warnings);

// The scene's triangle primitives (strips and fans become lists), each in its own space with its world
// matrix. Points and lines are skipped with a warning. Every accessor is range-checked and every float
// checked finite.
std::vector<ViewPrimitive> viewPrimitives(const GltfDocument::Impl& document,
                                          std::vector<std::string>& warnings);

// Where a primitive's variant reads a normal map: tangents, from the supplied TANGENT or generated from
// TEXCOORD_0 (mesh.hpp's computeSurfaceDerivatives, with glTF's handedness).
void ensureTangents(ViewPrimitive& primitive);

} // namespace texgraph
