// Anchor of the mvreid_studio_resources library: the studio's embedded files (translations
// under :/i18n, icon and default settings under :/mvreid) are added to it by CMake.
namespace mvreid {
int studioResourcesAnchor() { return 0; }
}  // namespace mvreid
