#include "codegen/test/mujoco_urdf.hpp"

#include <tinyxml2.h>

#include <cstring>
#include <stdexcept>
#include <vector>

namespace wbc::codegen {

// The URDF as MuJoCo should read it.
std::string UrdfForMujoco(const std::string& path, const std::string& root_link) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) throw std::runtime_error("cannot read " + path);
  tinyxml2::XMLElement* robot = doc.RootElement();
  std::vector<tinyxml2::XMLElement*> drop;
  for (tinyxml2::XMLElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "link") {
      for (tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string ctag = c->Name();
        if (ctag == "visual" || ctag == "collision") drop.push_back(c);
      }
    } else if (tag != "joint") {
      drop.push_back(e);  // <mujoco>, <gazebo>, <transmission>, <material>, ...
    }
  }
  for (tinyxml2::XMLElement* e : drop) e->Parent()->DeleteChild(e);
  tinyxml2::XMLElement* mj = doc.NewElement("mujoco");
  tinyxml2::XMLElement* compiler = doc.NewElement("compiler");
  compiler->SetAttribute("fusestatic", "true");
  compiler->SetAttribute("discardvisual", "true");
  compiler->SetAttribute("inertiafromgeom", "false");
  compiler->SetAttribute("balanceinertia", "false");
  compiler->SetAttribute("boundmass", "0");
  compiler->SetAttribute("boundinertia", "0");
  mj->InsertEndChild(compiler);
  robot->InsertFirstChild(mj);
  tinyxml2::XMLElement* world = doc.NewElement("link");
  world->SetAttribute("name", "mj_world_anchor");
  robot->InsertEndChild(world);
  tinyxml2::XMLElement* free = doc.NewElement("joint");
  free->SetAttribute("name", "mj_floating_base");
  free->SetAttribute("type", "floating");
  tinyxml2::XMLElement* parent = doc.NewElement("parent");
  parent->SetAttribute("link", "mj_world_anchor");
  tinyxml2::XMLElement* child = doc.NewElement("child");
  child->SetAttribute("link", root_link.c_str());
  free->InsertEndChild(parent);
  free->InsertEndChild(child);
  robot->InsertEndChild(free);
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

std::unique_ptr<Mujoco> LoadMujoco(const std::string& text) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), "robot.urdf", static_cast<int>(text.size())) != 0) {
    throw std::runtime_error("MuJoCo VFS is full");
  }
  const int f = mj_findFileVFS(vfs.get(), "robot.urdf");
  std::memcpy(vfs->filedata[f], text.data(), text.size());
  char error[1000] = "";
  auto out = std::make_unique<Mujoco>();
  out->m = mj_loadXML("robot.urdf", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!out->m) throw std::runtime_error(std::string("MuJoCo: ") + error);
  out->d = mj_makeData(out->m);
  return out;
}

}  // namespace wbc::codegen
