#include "ops/node_outline.hpp"

#include "gltf/node_transform.hpp"

namespace shrt {

void NodeOutline::visit(const NodeRecord& record, TextSpan text) {
    const size_t i = links.size();
    links.push_back({record.is_object, record.children});
    spans.push_back(text);
    Transform& t = transform.emplace_back(Transform::none);
    std::optional<mat4>* matrix = world_ ? &local.emplace_back() : nullptr;
    if (selector_) matched.push_back(selector_->matches(i, record.name));
    if (!record.is_object) return;
    std::string why;
    std::optional<NodeTransform> read = read_node_transform(record, why);
    if (!read) {
        t = Transform::unreadable;
        errors.emplace_back(i, std::move(why));
        return;
    }
    t = read->has_matrix ? (read->has_trs ? Transform::matrix_and_trs : Transform::matrix)
                         : (read->has_trs ? Transform::trs : Transform::neither);
    if (matrix) *matrix = read->matrix;
}

void NodeOutline::restart() { *this = NodeOutline(world_, selector_); }

std::unique_ptr<NodeVisitor> NodeOutline::part() const { return std::make_unique<NodeOutline>(world_, selector_); }

void NodeOutline::append(NodeVisitor& visitor, uint32_t items) {
    auto& part = static_cast<NodeOutline&>(visitor);
    const size_t first = size();
    for (NodeLinks& l : part.links) {
        if (l.children.shape == IndexList::Shape::items) {
            l.children.begin += items;
            l.children.end += items;
        }
    }
    links.insert(links.end(), part.links.begin(), part.links.end());
    spans.insert(spans.end(), part.spans.begin(), part.spans.end());
    transform.insert(transform.end(), part.transform.begin(), part.transform.end());
    for (auto& [node, why] : part.errors) errors.emplace_back(first + node, std::move(why));
    local.insert(local.end(), part.local.begin(), part.local.end());
    matched.insert(matched.end(), part.matched.begin(), part.matched.end());
    part.restart();
}

}  // namespace shrt
