# A project that uses an installed shrt: find_package(shrt) and shrt_add_asset().
# Built by tests/cli/install.sh against a temporary install prefix.
cmake_minimum_required(VERSION 3.25)
project(shrt_package_use NONE)
find_package(shrt 0.1 REQUIRED)
shrt_add_asset(scene_trs assets/scene.gltf ${SCENE_DIR}/scene.gltf rewrite --shear split)
shrt_add_asset(scene_baked assets/scene-baked.glb ${SCENE_DIR}/scene.gltf bake)
