# The instantiated tree (latched on /dronebee/tree, first message of a bag): BT.CPP v4 XML with
# subtrees expanded inline and every node carrying _uid, _fullpath and its ports as bound, plus a
# <TreeNodesModel> giving each ID's kind. Review tools draw the tree from this, never from files.
std_msgs/Header header
string main_tree_id
string xml
string hash            # FNV-1a 64 of xml, 16 hex digits
uint32 node_count
