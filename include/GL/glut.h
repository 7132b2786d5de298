/*
 * GL/glut.h -- the OpenGL Utility Toolkit interface of glemu's headless GLUT
 * (libglut.so.3, crate capi/glut).
 *
 * Written for the glemu project. It declares the GLUT 3.7 API and the freeglut
 * extensions programs commonly use (glutLeaveMainLoop, glutMainLoopEvent,
 * glutSetOption, glutCloseFunc, glutBitmapString, ...). Constants have the
 * values GLUT and freeglut give them: they are part of the binary interface.
 * Font handles are small integers cast to pointers, as in freeglut's header
 * on Windows; the library also accepts the addresses of freeglut's Linux font
 * symbols, so programs built against either header run on it.
 *
 * Headless: windows are off-screen OSMesa contexts; frames are written as PNG
 * files (see the crate documentation for GLEMU_GLUT_FRAMES, GLEMU_GLUT_OUT,
 * GLEMU_GLUT_KEYS and GLEMU_GLUT_FRAME_MS).
 *
 * Valid ISO C89 and C++98. Includes GL/gl.h and, like the classic GLUT header,
 * GL/glu.h.
 */

#ifndef __glut_h__
#define __glut_h__

#include <GL/gl.h>
#include <GL/glu.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GLUT_API_VERSION 4
#define GLUT_XLIB_IMPLEMENTATION 13
/* The freeglut extension functions declared below are available. */
#define GLUT_GLEMU 1

/* Display mode bits (glutInitDisplayMode). */
#define GLUT_RGB                   0
#define GLUT_RGBA                  GLUT_RGB
#define GLUT_INDEX                 1
#define GLUT_SINGLE                0
#define GLUT_DOUBLE                2
#define GLUT_ACCUM                 4
#define GLUT_ALPHA                 8
#define GLUT_DEPTH                 16
#define GLUT_STENCIL               32
#define GLUT_MULTISAMPLE           128
#define GLUT_STEREO                256
#define GLUT_LUMINANCE             512
#define GLUT_CAPTIONLESS           0x0400
#define GLUT_BORDERLESS            0x0800
#define GLUT_SRGB                  0x1000

/* Mouse buttons and their states. */
#define GLUT_LEFT_BUTTON           0
#define GLUT_MIDDLE_BUTTON         1
#define GLUT_RIGHT_BUTTON          2
#define GLUT_DOWN                  0
#define GLUT_UP                    1

/* Special keys (glutSpecialFunc). */
#define GLUT_KEY_F1                1
#define GLUT_KEY_F2                2
#define GLUT_KEY_F3                3
#define GLUT_KEY_F4                4
#define GLUT_KEY_F5                5
#define GLUT_KEY_F6                6
#define GLUT_KEY_F7                7
#define GLUT_KEY_F8                8
#define GLUT_KEY_F9                9
#define GLUT_KEY_F10               10
#define GLUT_KEY_F11               11
#define GLUT_KEY_F12               12
#define GLUT_KEY_LEFT              100
#define GLUT_KEY_UP                101
#define GLUT_KEY_RIGHT             102
#define GLUT_KEY_DOWN              103
#define GLUT_KEY_PAGE_UP           104
#define GLUT_KEY_PAGE_DOWN         105
#define GLUT_KEY_HOME              106
#define GLUT_KEY_END               107
#define GLUT_KEY_INSERT            108
#define GLUT_KEY_NUM_LOCK          0x006D
#define GLUT_KEY_BEGIN             0x006E
#define GLUT_KEY_DELETE            0x006F
#define GLUT_KEY_SHIFT_L           0x0070
#define GLUT_KEY_SHIFT_R           0x0071
#define GLUT_KEY_CTRL_L            0x0072
#define GLUT_KEY_CTRL_R            0x0073
#define GLUT_KEY_ALT_L             0x0074
#define GLUT_KEY_ALT_R             0x0075

/* Entry, menu, visibility and window status callback values. */
#define GLUT_LEFT                  0
#define GLUT_ENTERED               1
#define GLUT_MENU_NOT_IN_USE       0
#define GLUT_MENU_IN_USE           1
#define GLUT_NOT_VISIBLE           0
#define GLUT_VISIBLE               1
#define GLUT_HIDDEN                0
#define GLUT_FULLY_RETAINED        1
#define GLUT_PARTIALLY_RETAINED    2
#define GLUT_FULLY_COVERED         3

/* Colour index components and layers. */
#define GLUT_RED                   0
#define GLUT_GREEN                 1
#define GLUT_BLUE                  2
#define GLUT_NORMAL                0
#define GLUT_OVERLAY               1

/* Fonts. */
#define GLUT_STROKE_ROMAN          ((void *)0x0000)
#define GLUT_STROKE_MONO_ROMAN     ((void *)0x0001)
#define GLUT_BITMAP_9_BY_15        ((void *)0x0002)
#define GLUT_BITMAP_8_BY_13        ((void *)0x0003)
#define GLUT_BITMAP_TIMES_ROMAN_10 ((void *)0x0004)
#define GLUT_BITMAP_TIMES_ROMAN_24 ((void *)0x0005)
#define GLUT_BITMAP_HELVETICA_10   ((void *)0x0006)
#define GLUT_BITMAP_HELVETICA_12   ((void *)0x0007)
#define GLUT_BITMAP_HELVETICA_18   ((void *)0x0008)

/* glutGet. */
#define GLUT_WINDOW_X              0x0064
#define GLUT_WINDOW_Y              0x0065
#define GLUT_WINDOW_WIDTH          0x0066
#define GLUT_WINDOW_HEIGHT         0x0067
#define GLUT_WINDOW_BUFFER_SIZE    0x0068
#define GLUT_WINDOW_STENCIL_SIZE   0x0069
#define GLUT_WINDOW_DEPTH_SIZE     0x006A
#define GLUT_WINDOW_RED_SIZE       0x006B
#define GLUT_WINDOW_GREEN_SIZE     0x006C
#define GLUT_WINDOW_BLUE_SIZE      0x006D
#define GLUT_WINDOW_ALPHA_SIZE     0x006E
#define GLUT_WINDOW_ACCUM_RED_SIZE 0x006F
#define GLUT_WINDOW_ACCUM_GREEN_SIZE 0x0070
#define GLUT_WINDOW_ACCUM_BLUE_SIZE 0x0071
#define GLUT_WINDOW_ACCUM_ALPHA_SIZE 0x0072
#define GLUT_WINDOW_DOUBLEBUFFER   0x0073
#define GLUT_WINDOW_RGBA           0x0074
#define GLUT_WINDOW_PARENT         0x0075
#define GLUT_WINDOW_NUM_CHILDREN   0x0076
#define GLUT_WINDOW_COLORMAP_SIZE  0x0077
#define GLUT_WINDOW_NUM_SAMPLES    0x0078
#define GLUT_WINDOW_STEREO         0x0079
#define GLUT_WINDOW_CURSOR         0x007A
#define GLUT_WINDOW_FORMAT_ID      0x007B
#define GLUT_INIT_STATE            0x007C
#define GLUT_SCREEN_WIDTH          0x00C8
#define GLUT_SCREEN_HEIGHT         0x00C9
#define GLUT_SCREEN_WIDTH_MM       0x00CA
#define GLUT_SCREEN_HEIGHT_MM      0x00CB
#define GLUT_MENU_NUM_ITEMS        0x012C
#define GLUT_DISPLAY_MODE_POSSIBLE 0x0190
#define GLUT_INIT_WINDOW_X         0x01F4
#define GLUT_INIT_WINDOW_Y         0x01F5
#define GLUT_INIT_WINDOW_WIDTH     0x01F6
#define GLUT_INIT_WINDOW_HEIGHT    0x01F7
#define GLUT_INIT_DISPLAY_MODE     0x01F8
#define GLUT_ELAPSED_TIME          0x02BC

/* freeglut's glutGet / glutSetOption values. */
#define GLUT_ACTION_ON_WINDOW_CLOSE 0x01F9
#define GLUT_VERSION               0x01FC
#define GLUT_ACTION_EXIT           0
#define GLUT_ACTION_GLUTMAINLOOP_RETURNS 1
#define GLUT_ACTION_CONTINUE_EXECUTION   2

/* glutDeviceGet. */
#define GLUT_HAS_KEYBOARD          0x0258
#define GLUT_HAS_MOUSE             0x0259
#define GLUT_HAS_SPACEBALL         0x025A
#define GLUT_HAS_DIAL_AND_BUTTON_BOX 0x025B
#define GLUT_HAS_TABLET            0x025C
#define GLUT_NUM_MOUSE_BUTTONS     0x025D
#define GLUT_NUM_SPACEBALL_BUTTONS 0x025E
#define GLUT_NUM_BUTTON_BOX_BUTTONS 0x025F
#define GLUT_NUM_DIALS             0x0260
#define GLUT_NUM_TABLET_BUTTONS    0x0261
#define GLUT_DEVICE_IGNORE_KEY_REPEAT 0x0262
#define GLUT_DEVICE_KEY_REPEAT     0x0263
#define GLUT_HAS_JOYSTICK          0x0264
#define GLUT_OWNS_JOYSTICK         0x0265
#define GLUT_JOYSTICK_BUTTONS      0x0266
#define GLUT_JOYSTICK_AXES         0x0267
#define GLUT_JOYSTICK_POLL_RATE    0x0268

/* glutLayerGet. */
#define GLUT_OVERLAY_POSSIBLE      0x0320
#define GLUT_LAYER_IN_USE          0x0321
#define GLUT_HAS_OVERLAY           0x0322
#define GLUT_TRANSPARENT_INDEX     0x0323
#define GLUT_NORMAL_DAMAGED        0x0324
#define GLUT_OVERLAY_DAMAGED       0x0325

/* glutVideoResizeGet. */
#define GLUT_VIDEO_RESIZE_POSSIBLE 0x0384
#define GLUT_VIDEO_RESIZE_IN_USE   0x0385
#define GLUT_VIDEO_RESIZE_X_DELTA  0x0386
#define GLUT_VIDEO_RESIZE_Y_DELTA  0x0387
#define GLUT_VIDEO_RESIZE_WIDTH_DELTA 0x0388
#define GLUT_VIDEO_RESIZE_HEIGHT_DELTA 0x0389
#define GLUT_VIDEO_RESIZE_X        0x038A
#define GLUT_VIDEO_RESIZE_Y        0x038B
#define GLUT_VIDEO_RESIZE_WIDTH    0x038C
#define GLUT_VIDEO_RESIZE_HEIGHT   0x038D

/* glutGetModifiers. */
#define GLUT_ACTIVE_SHIFT          1
#define GLUT_ACTIVE_CTRL           2
#define GLUT_ACTIVE_ALT            4

/* glutSetCursor. */
#define GLUT_CURSOR_RIGHT_ARROW    0
#define GLUT_CURSOR_LEFT_ARROW     1
#define GLUT_CURSOR_INFO           2
#define GLUT_CURSOR_DESTROY        3
#define GLUT_CURSOR_HELP           4
#define GLUT_CURSOR_CYCLE          5
#define GLUT_CURSOR_SPRAY          6
#define GLUT_CURSOR_WAIT           7
#define GLUT_CURSOR_TEXT           8
#define GLUT_CURSOR_CROSSHAIR      9
#define GLUT_CURSOR_UP_DOWN        10
#define GLUT_CURSOR_LEFT_RIGHT     11
#define GLUT_CURSOR_TOP_SIDE       12
#define GLUT_CURSOR_BOTTOM_SIDE    13
#define GLUT_CURSOR_LEFT_SIDE      14
#define GLUT_CURSOR_RIGHT_SIDE     15
#define GLUT_CURSOR_TOP_LEFT_CORNER 16
#define GLUT_CURSOR_TOP_RIGHT_CORNER 17
#define GLUT_CURSOR_BOTTOM_RIGHT_CORNER 18
#define GLUT_CURSOR_BOTTOM_LEFT_CORNER 19
#define GLUT_CURSOR_INHERIT        100
#define GLUT_CURSOR_NONE           101
#define GLUT_CURSOR_FULL_CROSSHAIR 102

/* Key repeat and game mode. */
#define GLUT_KEY_REPEAT_OFF        0
#define GLUT_KEY_REPEAT_ON         1
#define GLUT_KEY_REPEAT_DEFAULT    2
#define GLUT_JOYSTICK_BUTTON_A     1
#define GLUT_JOYSTICK_BUTTON_B     2
#define GLUT_JOYSTICK_BUTTON_C     4
#define GLUT_JOYSTICK_BUTTON_D     8
#define GLUT_GAME_MODE_ACTIVE      0x0000
#define GLUT_GAME_MODE_POSSIBLE    0x0001
#define GLUT_GAME_MODE_WIDTH       0x0002
#define GLUT_GAME_MODE_HEIGHT      0x0003
#define GLUT_GAME_MODE_PIXEL_DEPTH 0x0004
#define GLUT_GAME_MODE_REFRESH_RATE 0x0005
#define GLUT_GAME_MODE_DISPLAY_CHANGED 0x0006

/* Initialisation. */
extern void glutInit(int *argcp, char **argv);
extern void glutInitDisplayMode(unsigned int mode);
extern void glutInitDisplayString(const char *string);
extern void glutInitWindowPosition(int x, int y);
extern void glutInitWindowSize(int width, int height);
extern void glutMainLoop(void);

/* Windows. */
extern int glutCreateWindow(const char *title);
extern int glutCreateSubWindow(int win, int x, int y, int width, int height);
extern void glutDestroyWindow(int win);
extern void glutPostRedisplay(void);
extern void glutPostWindowRedisplay(int win);
extern void glutSwapBuffers(void);
extern int glutGetWindow(void);
extern void glutSetWindow(int win);
extern void glutSetWindowTitle(const char *title);
extern void glutSetIconTitle(const char *title);
extern void glutPositionWindow(int x, int y);
extern void glutReshapeWindow(int width, int height);
extern void glutPopWindow(void);
extern void glutPushWindow(void);
extern void glutIconifyWindow(void);
extern void glutShowWindow(void);
extern void glutHideWindow(void);
extern void glutFullScreen(void);
extern void glutSetCursor(int cursor);
extern void glutWarpPointer(int x, int y);

/* Overlays (accepted; there are none). */
extern void glutEstablishOverlay(void);
extern void glutRemoveOverlay(void);
extern void glutUseLayer(GLenum layer);
extern void glutPostOverlayRedisplay(void);
extern void glutPostWindowOverlayRedisplay(int win);
extern void glutShowOverlay(void);
extern void glutHideOverlay(void);

/* Menus (accepted; a headless window never pops one up). */
extern int glutCreateMenu(void (*func)(int value));
extern void glutDestroyMenu(int menu);
extern int glutGetMenu(void);
extern void glutSetMenu(int menu);
extern void glutAddMenuEntry(const char *label, int value);
extern void glutAddSubMenu(const char *label, int submenu);
extern void glutChangeToMenuEntry(int item, const char *label, int value);
extern void glutChangeToSubMenu(int item, const char *label, int submenu);
extern void glutRemoveMenuItem(int item);
extern void glutAttachMenu(int button);
extern void glutDetachMenu(int button);

/* Callbacks (per window, except idle, timers and menu status). */
extern void glutDisplayFunc(void (*func)(void));
extern void glutReshapeFunc(void (*func)(int width, int height));
extern void glutKeyboardFunc(void (*func)(unsigned char key, int x, int y));
extern void glutMouseFunc(void (*func)(int button, int state, int x, int y));
extern void glutMotionFunc(void (*func)(int x, int y));
extern void glutPassiveMotionFunc(void (*func)(int x, int y));
extern void glutEntryFunc(void (*func)(int state));
extern void glutVisibilityFunc(void (*func)(int state));
extern void glutIdleFunc(void (*func)(void));
extern void glutTimerFunc(unsigned int millis, void (*func)(int value), int value);
extern void glutMenuStateFunc(void (*func)(int state));
extern void glutSpecialFunc(void (*func)(int key, int x, int y));
extern void glutSpaceballMotionFunc(void (*func)(int x, int y, int z));
extern void glutSpaceballRotateFunc(void (*func)(int x, int y, int z));
extern void glutSpaceballButtonFunc(void (*func)(int button, int state));
extern void glutButtonBoxFunc(void (*func)(int button, int state));
extern void glutDialsFunc(void (*func)(int dial, int value));
extern void glutTabletMotionFunc(void (*func)(int x, int y));
extern void glutTabletButtonFunc(void (*func)(int button, int state, int x, int y));
extern void glutMenuStatusFunc(void (*func)(int status, int x, int y));
extern void glutOverlayDisplayFunc(void (*func)(void));
extern void glutWindowStatusFunc(void (*func)(int state));
extern void glutKeyboardUpFunc(void (*func)(unsigned char key, int x, int y));
extern void glutSpecialUpFunc(void (*func)(int key, int x, int y));
extern void glutJoystickFunc(void (*func)(unsigned int buttonMask, int x, int y, int z), int pollInterval);

/* Colour map (colour-index windows are not provided). */
extern void glutSetColor(int ndx, GLfloat red, GLfloat green, GLfloat blue);
extern GLfloat glutGetColor(int ndx, int component);
extern void glutCopyColormap(int win);

/* State. */
extern int glutGet(GLenum type);
extern int glutDeviceGet(GLenum type);
extern int glutExtensionSupported(const char *name);
extern int glutGetModifiers(void);
extern int glutLayerGet(GLenum type);

/* Fonts. */
extern void glutBitmapCharacter(void *font, int character);
extern int glutBitmapWidth(void *font, int character);
extern void glutStrokeCharacter(void *font, int character);
extern int glutStrokeWidth(void *font, int character);
extern int glutBitmapLength(void *font, const unsigned char *string);
extern int glutStrokeLength(void *font, const unsigned char *string);

/* Shapes (tessellated as freeglut 3.4 does). */
extern void glutWireSphere(GLdouble radius, GLint slices, GLint stacks);
extern void glutSolidSphere(GLdouble radius, GLint slices, GLint stacks);
extern void glutWireCone(GLdouble base, GLdouble height, GLint slices, GLint stacks);
extern void glutSolidCone(GLdouble base, GLdouble height, GLint slices, GLint stacks);
extern void glutWireCube(GLdouble size);
extern void glutSolidCube(GLdouble size);
extern void glutWireTorus(GLdouble innerRadius, GLdouble outerRadius, GLint sides, GLint rings);
extern void glutSolidTorus(GLdouble innerRadius, GLdouble outerRadius, GLint sides, GLint rings);
extern void glutWireDodecahedron(void);
extern void glutSolidDodecahedron(void);
extern void glutWireTeapot(GLdouble size);
extern void glutSolidTeapot(GLdouble size);
extern void glutWireOctahedron(void);
extern void glutSolidOctahedron(void);
extern void glutWireTetrahedron(void);
extern void glutSolidTetrahedron(void);
extern void glutWireIcosahedron(void);
extern void glutSolidIcosahedron(void);

/* Video resizing and miscellany. */
extern int glutVideoResizeGet(GLenum param);
extern void glutSetupVideoResizing(void);
extern void glutStopVideoResizing(void);
extern void glutVideoResize(int x, int y, int width, int height);
extern void glutVideoPan(int x, int y, int width, int height);
extern void glutReportErrors(void);
extern void glutIgnoreKeyRepeat(int ignore);
extern void glutSetKeyRepeat(int repeatMode);
extern void glutForceJoystickFunc(void);

/* Game mode (never entered). */
extern void glutGameModeString(const char *string);
extern int glutEnterGameMode(void);
extern void glutLeaveGameMode(void);
extern int glutGameModeGet(GLenum mode);

/* freeglut extensions. */
extern void glutMainLoopEvent(void);
extern void glutLeaveMainLoop(void);
extern void glutSetOption(GLenum option, int value);
extern void glutCloseFunc(void (*func)(void));
extern void glutWMCloseFunc(void (*func)(void));
extern void glutFullScreenToggle(void);
extern void glutLeaveFullScreen(void);
extern void *glutGetWindowData(void);
extern void glutSetWindowData(void *data);
extern int glutBitmapHeight(void *font);
extern GLfloat glutStrokeHeight(void *font);
extern GLfloat glutStrokeWidthf(void *font, int character);
extern GLfloat glutStrokeLengthf(void *font, const unsigned char *string);
extern void glutBitmapString(void *font, const unsigned char *string);
extern void glutStrokeString(void *font, const unsigned char *string);
extern void glutWireCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks);
extern void glutSolidCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks);
extern void glutWireRhombicDodecahedron(void);
extern void glutSolidRhombicDodecahedron(void);
extern void glutInitContextVersion(int majorVersion, int minorVersion);
extern void glutInitContextFlags(int flags);
extern void glutInitContextProfile(int profile);
/* The GL function of that name, or NULL; cast it to the function's type. */
#ifdef __cplusplus
typedef void (*GLUTproc)(void);
#else
typedef void (*GLUTproc)();
#endif
extern GLUTproc glutGetProcAddress(const char *procName);

#ifdef __cplusplus
}
#endif

#endif /* __glut_h__ */
