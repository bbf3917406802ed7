/*
 * Preloaded in the ParaView environment (vtkfx-paraview-env.sh run): every expat parser is made
 * with reparse deferral off, as expat 2.5 parsed.
 *
 * Debian bookworm's security updates of expat 2.5.0 (2.5.0-1+deb12u2 and later) carry expat
 * 2.6's reparse deferral (CVE-2023-52425). VTK 9.2's vtkXMLDataParser, in ParaView 5.11, ends
 * the document where "<AppendedData" begins and goes on feeding the parser; with deferral that
 * fails ("not well-formed (invalid token)"), so no XML file with appended data can be read, and
 * neither can the XML ParaView's ordered compositing sends between ranks to redistribute
 * translucent geometry (half the picture goes missing at -np 2). Fixed in VTK by
 * "vtkXMLDataParser: track AppendedData state explicitly" (db8f9efc, VTK 9.4; 3efa07ad on the
 * 9.3 branch); ParaView 5.11 predates it. Without XML_SetReparseDeferralEnabled (expat without
 * deferral) this changes nothing.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stddef.h>

typedef struct XML_ParserStruct* XML_Parser;
typedef char XML_Char;
typedef unsigned char XML_Bool;
typedef struct XML_Memory_Handling_Suite XML_Memory_Handling_Suite;

/* expat's own function: the next definition, or, where a library loaded expat privately (Mesa's
   drivers do, for their configuration files), expat's library itself */
static void* Expat(const char* name)
{
  void* function = dlsym(RTLD_NEXT, name);
  if (!function)
  {
    void* expat = dlopen("libexpat.so.1", RTLD_NOW | RTLD_LOCAL);
    function = expat ? dlsym(expat, name) : NULL;
  }
  return function;
}

static XML_Parser WithoutDeferral(XML_Parser parser)
{
  typedef XML_Bool (*SetDeferral)(XML_Parser, XML_Bool);
  SetDeferral set = (SetDeferral)Expat("XML_SetReparseDeferralEnabled");
  if (parser && set)
  {
    set(parser, 0);
  }
  return parser;
}

XML_Parser XML_ParserCreate(const XML_Char* encoding)
{
  typedef XML_Parser (*Create)(const XML_Char*);
  Create create = (Create)Expat("XML_ParserCreate");
  return create ? WithoutDeferral(create(encoding)) : NULL;
}

XML_Parser XML_ParserCreateNS(const XML_Char* encoding, XML_Char separator)
{
  typedef XML_Parser (*Create)(const XML_Char*, XML_Char);
  Create create = (Create)Expat("XML_ParserCreateNS");
  return create ? WithoutDeferral(create(encoding, separator)) : NULL;
}

XML_Parser XML_ParserCreate_MM(
  const XML_Char* encoding, const XML_Memory_Handling_Suite* memory, const XML_Char* separator)
{
  typedef XML_Parser (*Create)(
    const XML_Char*, const XML_Memory_Handling_Suite*, const XML_Char*);
  Create create = (Create)Expat("XML_ParserCreate_MM");
  return create ? WithoutDeferral(create(encoding, memory, separator)) : NULL;
}
